#pragma once
// Independent reference answers for the closest-point tests: dense sampling of the parameter
// domain, then golden-section refinement around the best sample. The distances are convex in
// the parameters, so the refined minimum is the global one; it never uses the code under test.
#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "core/vec.hpp"

namespace stemsim::test {

/// Minimum of a convex f on [lo, hi]: golden-section search.
template <class F>
double golden_min(const F& f, double lo, double hi, int iterations = 48) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  for (int i = 0; i < iterations; ++i) {
    if (f1 <= f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = f(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = f(x2);
    }
  }
  return std::min({f1, f2, f(lo), f(hi)});
}

/// Dense samples of a convex f on [0,1], then golden section in the bracket of the best one.
template <class F>
double sampled_min(const F& f, int samples = 64) {
  int best = 0;
  double best_value = f(0.0);
  for (int i = 1; i <= samples; ++i) {
    const double v = f(static_cast<double>(i) / samples);
    if (v < best_value) {
      best_value = v;
      best = i;
    }
  }
  const double lo = std::max(0, best - 1) / static_cast<double>(samples);
  const double hi = std::min(samples, best + 1) / static_cast<double>(samples);
  return std::min(best_value, golden_min(f, lo, hi));
}

inline Vec3 lerp(const Vec3& a, const Vec3& b, double t) { return a + t * (b - a); }

/// min over s, t of |p(s) - q(t)|.
inline double brute_segment_segment(const Vec3& p0, const Vec3& p1, const Vec3& q0,
                                    const Vec3& q1) {
  return sampled_min([&](double s) {
    const Vec3 x = lerp(p0, p1, s);
    return sampled_min([&](double t) { return (x - lerp(q0, q1, t)).norm(); }, 32);
  });
}

/// Distance of x to the triangle: dense sampling of barycentric (u, v), u + v <= 1, with the
/// inner variable refined. Slow; used to check reference_point_triangle.
inline double sampled_point_triangle(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c) {
  return sampled_min(
      [&](double u) {
        return sampled_min(
            [&](double w) {
              const double v = (1.0 - u) * w;  // v in [0, 1 - u]
              return (x - (a + u * (b - a) + v * (c - a))).norm();
            },
            32);
      },
      48);
}

inline double reference_point_segment(const Vec3& x, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double t =
      d.squaredNorm() > 0.0 ? std::clamp((x - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
  return (x - (a + t * d)).norm();
}

/// Distance of x to the triangle by a different route than the code under test: if the
/// projection onto the plane is inside (signed sub-areas), the plane distance; otherwise the
/// closest of the three edges.
inline double reference_point_triangle(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c) {
  const double edges = std::min({reference_point_segment(x, a, b), reference_point_segment(x, b, c),
                                 reference_point_segment(x, c, a)});
  const Vec3 n = (b - a).cross(c - a);
  if (n.squaredNorm() <= 1e-20 * (b - a).squaredNorm() * (c - a).squaredNorm()) return edges;
  const Vec3 xp = x - ((x - a).dot(n) / n.squaredNorm()) * n;
  const bool inside = n.dot((b - a).cross(xp - a)) >= 0.0 && n.dot((c - b).cross(xp - b)) >= 0.0 &&
                      n.dot((a - c).cross(xp - c)) >= 0.0;
  return inside ? std::min(edges, (x - xp).norm()) : edges;
}

/// min over s of the triangle distance of the segment point.
inline double brute_segment_triangle(const Vec3& p0, const Vec3& p1, const Vec3& a, const Vec3& b,
                                     const Vec3& c) {
  return sampled_min([&](double s) { return reference_point_triangle(lerp(p0, p1, s), a, b, c); },
                     64);
}

/// Random geometry at stem scale (lengths 1e-3 .. 5e-2 m).
class RandomGeometry {
 public:
  explicit RandomGeometry(unsigned seed) : rng_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<>(lo, hi)(rng_); }
  double length() { return std::exp(uniform(std::log(1e-3), std::log(5e-2))); }  // m
  Vec3 direction() {
    std::normal_distribution<> n(0.0, 1.0);
    Vec3 d(n(rng_), n(rng_), n(rng_));
    return d.normalized();
  }
  Vec3 point(double half_box = 0.03) {  // m
    return Vec3(uniform(-half_box, half_box), uniform(-half_box, half_box),
                uniform(-half_box, half_box));
  }
  /// A unit vector perpendicular to d.
  Vec3 perpendicular(const Vec3& d) {
    Vec3 r = direction();
    Vec3 p = r - r.dot(d) * d;
    while (p.norm() < 1e-3) {
      r = direction();
      p = r - r.dot(d) * d;
    }
    return p.normalized();
  }
  std::mt19937_64& rng() { return rng_; }

 private:
  std::mt19937_64 rng_;
};

}  // namespace stemsim::test
