#include "contact/point_laws.hpp"

#include "contact/damping.hpp"

namespace stemsim {

HertzLaw::HertzLaw(double k, double restitution)
    : k_(k),
      e_(restitution),
      beta_(restitution >= 1.0 ? 0.0 : hertz_damping_parameter(restitution)) {}

}  // namespace stemsim
