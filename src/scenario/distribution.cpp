// Distribution sampling (physics.md §1, "Biological variation"): per-stem values drawn from a
// seeded 64-bit Mersenne Twister. The uniform and normal variates are computed here (not with
// <random>'s distributions) so a seed gives the same stems with every standard library.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "scenario/distribution_math.hpp"
#include "scenario/scenario.hpp"

namespace stemsim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kMaxRejections = 1000000;

/// Uniform in [0, 1) from the top 53 bits of one draw.
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

/// Standard normal by Box–Muller (one variate from two uniforms).
double standard_normal(std::mt19937_64& rng) {
  const double u1 = 1.0 - uniform01(rng);  // (0, 1]: log is finite
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

bool inside(const Distribution& d, double x) { return !d.truncated || (x >= d.min && x <= d.max); }

}  // namespace

double Distribution::sample(std::mt19937_64& rng) const {
  switch (kind) {
    case Kind::Constant:
      return value;
    case Kind::Uniform:
      return min + (max - min) * uniform01(rng);
    case Kind::Empirical: {
      const double u = uniform01(rng);
      if (weights.empty()) {
        const auto i = std::min(values.size() - 1, static_cast<std::size_t>(u * values.size()));
        return values[i];
      }
      const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
      double cumulative = 0.0;
      for (std::size_t i = 0; i < values.size(); ++i) {
        cumulative += weights[i];
        if (u * total < cumulative) return values[i];
      }
      return values.back();
    }
    case Kind::Normal:
    case Kind::Lognormal: {
      // Truncation by rejection; the reader guarantees the bounds keep >= 0.1 % of the mass,
      // so the cap is never reached in practice (then the draw is clamped).
      const LognormalParams ln = lognormal_params(mean, sd);
      double x = mean;
      for (int attempt = 0; attempt < kMaxRejections; ++attempt) {
        const double z = standard_normal(rng);
        x = kind == Kind::Normal ? mean + sd * z : std::exp(ln.mu + ln.sigma * z);
        if (inside(*this, x)) return x;
      }
      return std::clamp(x, min, max);
    }
  }
  return value;
}

double Distribution::nominal() const {
  switch (kind) {
    case Kind::Constant:
      return value;
    case Kind::Uniform:
      return 0.5 * (min + max);
    case Kind::Empirical: {
      if (weights.empty())
        return std::accumulate(values.begin(), values.end(), 0.0) / values.size();
      double sum = 0.0, total = 0.0;
      for (std::size_t i = 0; i < values.size(); ++i) {
        sum += weights[i] * values[i];
        total += weights[i];
      }
      return sum / total;
    }
    case Kind::Normal:
      return truncated ? truncated_normal_mean(mean, sd, min, max) : mean;
    case Kind::Lognormal:
      return truncated ? truncated_lognormal_mean(mean, sd, min, max) : mean;
  }
  return value;
}

double Distribution::lowest() const {
  switch (kind) {
    case Kind::Constant:
      return value;
    case Kind::Uniform:
      return min;
    case Kind::Empirical:
      return *std::min_element(values.begin(), values.end());
    case Kind::Normal:
      return sd == 0.0 ? mean : (truncated ? min : -kInf);
    case Kind::Lognormal:
      return sd == 0.0 ? mean : (truncated ? std::max(min, 0.0) : 0.0);
  }
  return value;
}

double Distribution::highest() const {
  switch (kind) {
    case Kind::Constant:
      return value;
    case Kind::Uniform:
      return max;
    case Kind::Empirical:
      return *std::max_element(values.begin(), values.end());
    case Kind::Normal:
    case Kind::Lognormal:
      return sd == 0.0 ? mean : (truncated ? max : kInf);
  }
  return value;
}

}  // namespace stemsim
