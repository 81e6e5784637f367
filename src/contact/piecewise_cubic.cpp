#include "contact/piecewise_cubic.hpp"

#include <algorithm>
#include <cmath>

namespace stemsim {

namespace {

/// Shape-preserving end slope (three-point, non-centred; Moler NCM pchipend).
double pchip_end_slope(double h0, double h1, double del0, double del1) {
  double d = ((2.0 * h0 + h1) * del0 - h0 * del1) / (h0 + h1);
  if (d * del0 <= 0.0) return 0.0;  // sign differs from the adjacent secant
  if (del0 * del1 < 0.0 && std::abs(d) > std::abs(3.0 * del0)) return 3.0 * del0;
  return d;
}

/// PCHIP knot slopes for points x[first..], y[first..].
std::vector<double> pchip_slopes(const std::vector<double>& x, const std::vector<double>& y,
                                 std::size_t first) {
  const std::size_t n = x.size() - first;
  std::vector<double> h(n - 1), del(n - 1), m(n, 0.0);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = x[first + i + 1] - x[first + i];
    del[i] = (y[first + i + 1] - y[first + i]) / h[i];
  }
  if (n == 2) {
    m[0] = m[1] = del[0];
    return m;
  }
  for (std::size_t k = 1; k + 1 < n; ++k) {
    if (del[k - 1] * del[k] <= 0.0) continue;  // local extremum or flat: slope 0
    const double w1 = 2.0 * h[k] + h[k - 1];
    const double w2 = h[k] + 2.0 * h[k - 1];
    m[k] = (w1 + w2) / (w1 / del[k - 1] + w2 / del[k]);
  }
  m[0] = pchip_end_slope(h[0], h[1], del[0], del[1]);
  m[n - 1] = pchip_end_slope(h[n - 2], h[n - 3], del[n - 2], del[n - 3]);
  return m;
}

}  // namespace

PiecewiseCubic PiecewiseCubic::pchip(const std::vector<double>& x, const std::vector<double>& y,
                                     bool linear_first_piece) {
  const std::size_t n = x.size();
  std::vector<double> s0(n - 1), s1(n - 1);
  std::size_t first = 0;
  if (linear_first_piece) {
    s0[0] = s1[0] = (y[1] - y[0]) / (x[1] - x[0]);
    first = 1;
  }
  if (n - first >= 2) {
    const std::vector<double> m = pchip_slopes(x, y, first);
    for (std::size_t i = first; i + 1 < n; ++i) {
      s0[i] = m[i - first];
      s1[i] = m[i + 1 - first];
    }
  }
  return hermite(x, y, s0, s1);
}

PiecewiseCubic PiecewiseCubic::hermite(const std::vector<double>& x, const std::vector<double>& y,
                                       const std::vector<double>& slope_start,
                                       const std::vector<double>& slope_end) {
  PiecewiseCubic pc;
  const std::size_t n = x.size();
  pc.pieces_.resize(n - 1);
  double integral = 0.0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    Piece& p = pc.pieces_[i];
    p.x0 = x[i];
    p.h = x[i + 1] - x[i];
    const double del = (y[i + 1] - y[i]) / p.h;
    const double m0 = slope_start[i], m1 = slope_end[i];
    p.a = y[i];
    p.b = m0;
    p.c = (3.0 * del - 2.0 * m0 - m1) / p.h;
    p.e = (m0 + m1 - 2.0 * del) / (p.h * p.h);
    p.integral_before = integral;
    const double u = p.h;
    integral += u * (p.a + u * (p.b / 2.0 + u * (p.c / 3.0 + u * p.e / 4.0)));
  }
  pc.x_end_ = x.back();
  pc.y_end_ = y.back();
  pc.s_end_ = slope_end.back();
  pc.integral_end_ = integral;
  return pc;
}

const PiecewiseCubic::Piece* PiecewiseCubic::piece_at(double x) const {
  if (x >= x_end_) return nullptr;
  // Last piece whose x0 <= x (the first piece also serves x below the first knot).
  auto it = std::upper_bound(pieces_.begin(), pieces_.end(), x,
                             [](double v, const Piece& p) { return v < p.x0; });
  if (it == pieces_.begin()) return &pieces_.front();
  return &*(it - 1);
}

double PiecewiseCubic::value(double x) const {
  const Piece* p = piece_at(x);
  if (!p) return y_end_ + s_end_ * (x - x_end_);
  const double u = x - p->x0;
  if (u < 0.0) return p->a + p->b * u;  // below the first knot: linear
  return p->a + u * (p->b + u * (p->c + u * p->e));
}

double PiecewiseCubic::slope(double x) const {
  const Piece* p = piece_at(x);
  if (!p) return s_end_;
  const double u = x - p->x0;
  if (u < 0.0) return p->b;
  return p->b + u * (2.0 * p->c + 3.0 * u * p->e);
}

double PiecewiseCubic::integral(double x) const {
  const Piece* p = piece_at(x);
  if (!p) {
    const double u = x - x_end_;
    return integral_end_ + u * (y_end_ + 0.5 * s_end_ * u);
  }
  const double u = x - p->x0;
  if (u < 0.0) return u * (p->a + 0.5 * p->b * u);
  return p->integral_before + u * (p->a + u * (p->b / 2.0 + u * (p->c / 3.0 + u * p->e / 4.0)));
}

PiecewiseCubic::Sample PiecewiseCubic::sample(double x) const {
  const Piece* p = piece_at(x);
  if (!p) {
    const double u = x - x_end_;
    return {y_end_ + s_end_ * u, s_end_, integral_end_ + u * (y_end_ + 0.5 * s_end_ * u)};
  }
  const double u = x - p->x0;
  if (u < 0.0) return {p->a + p->b * u, p->b, u * (p->a + 0.5 * p->b * u)};
  return {p->a + u * (p->b + u * (p->c + u * p->e)), p->b + u * (2.0 * p->c + 3.0 * u * p->e),
          p->integral_before + u * (p->a + u * (p->b / 2.0 + u * (p->c / 3.0 + u * p->e / 4.0)))};
}

double PiecewiseCubic::max_slope(double x_limit) const {
  double best = pieces_.front().b;
  for (const Piece& p : pieces_) {
    if (x_limit < p.x0) break;
    const double u_max = std::min(p.h, x_limit - p.x0);
    auto s = [&p](double u) { return p.b + u * (2.0 * p.c + 3.0 * u * p.e); };
    best = std::max({best, s(0.0), s(u_max)});
    if (p.e != 0.0) {
      const double u_vertex = -p.c / (3.0 * p.e);
      if (u_vertex > 0.0 && u_vertex < u_max) best = std::max(best, s(u_vertex));
    }
  }
  if (x_limit > x_end_) best = std::max(best, s_end_);
  return best;
}

}  // namespace stemsim
