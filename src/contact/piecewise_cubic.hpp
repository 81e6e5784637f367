#pragma once
// A C0/C1 piecewise cubic y(x) stored as per-piece polynomials, with exact value, slope and
// integral, and linear extrapolation past the last knot. Built by monotone PCHIP
// (physics.md §2: "interpolated monotonically, never overshooting") or from explicit Hermite
// data (value and both end slopes per piece). Evaluation allocates nothing: one binary search
// over the knots, then a cubic.
#include <vector>

namespace stemsim {

class PiecewiseCubic {
 public:
  /// One piece on [x0, x0 + h]: p(u) = a + b u + c u^2 + e u^3, u = x - x0.
  struct Piece {
    double x0 = 0.0, h = 0.0;
    double a = 0.0, b = 0.0, c = 0.0, e = 0.0;
    double integral_before = 0.0;  // integral of y from the first knot to x0
  };

  PiecewiseCubic() = default;

  /// Monotone PCHIP (Fritsch–Carlson framework with the Fritsch–Butland/Brodlie weighted
  /// harmonic mean of neighbouring secants at interior knots and the shape-preserving
  /// three-point formula at the ends, as in Moler "Numerical Computing with MATLAB" §3.6 and
  /// scipy PchipInterpolator). Passes through every point and never leaves [y_i, y_i+1] on a
  /// piece. Requires x strictly increasing and at least 2 points (caller validates).
  /// `linear_first_piece`: the piece [x_0, x_1] is the straight secant (the PCHIP slopes are
  /// computed from x_1 on, as if x_0 were not there).
  static PiecewiseCubic pchip(const std::vector<double>& x, const std::vector<double>& y,
                              bool linear_first_piece = false);

  /// Cubic Hermite piece by piece: piece i spans [x_i, x_i+1] with end values y_i, y_i+1 and
  /// end slopes slope_start[i], slope_end[i]. Extrapolation uses slope_end.back().
  static PiecewiseCubic hermite(const std::vector<double>& x, const std::vector<double>& y,
                                const std::vector<double>& slope_start,
                                const std::vector<double>& slope_end);

  /// Value; below the first knot the first piece's start slope continues linearly, past the
  /// last knot the last piece's end slope.
  double value(double x) const;
  double slope(double x) const;
  /// Integral of value() from the first knot to x (negative for x below it). Exact.
  double integral(double x) const;
  /// value(x), slope(x) and integral(x) with one knot search.
  struct Sample {
    double value = 0.0, slope = 0.0, integral = 0.0;
  };
  Sample sample(double x) const;
  /// Largest slope on [first knot, x_limit] (exact: each piece's slope is a quadratic).
  double max_slope(double x_limit) const;

  double first_x() const { return pieces_.front().x0; }
  double last_x() const { return x_end_; }
  double end_value() const { return y_end_; }
  double end_slope() const { return s_end_; }
  const std::vector<Piece>& pieces() const { return pieces_; }

 private:
  const Piece* piece_at(double x) const;  // nullptr past the last knot

  std::vector<Piece> pieces_;
  double x_end_ = 0.0;         // last knot
  double y_end_ = 0.0;         // value at the last knot
  double s_end_ = 0.0;         // slope used past the last knot
  double integral_end_ = 0.0;  // integral up to the last knot
};

}  // namespace stemsim
