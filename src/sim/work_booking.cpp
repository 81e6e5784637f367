#include "sim/work_booking.hpp"

#include "core/parallel.hpp"

namespace stemsim {

namespace {

struct WorkSums {
  double damping = 0.0, friction = 0.0, external = 0.0;
  WorkSums& operator+=(const WorkSums& o) {
    damping += o.damping;
    friction += o.friction;
    external += o.external;
    return *this;
  }
};

/// Sum over segments of c.force . v(i) + c.torque . w(i) for each category (index order).
template <class Velocity, class Spin>
CategoryWork category_sums(const Model& model, const BookedForces& booked, Velocity&& v, Spin&& w) {
  const auto n = static_cast<long>(model.segments.size());
  const WorkSums s = sum_in_index_order<WorkSums>(n, [&](long i, WorkSums& sum) {
    const Vec3 vi = v(i), wi = w(i);
    auto rate = [&](const BookedForces::Category& c) { return c.force[i].dot(vi) + c.torque[i].dot(wi); };
    sum.damping += rate(booked.damping);
    sum.friction += rate(booked.friction);
    sum.external += rate(booked.external);
  });
  return {s.damping, s.friction, s.external};
}

CategoryWork combine(const CategoryWork& a, double fa, const CategoryWork& b, double fb) {
  return {fa * a.damping + fb * b.damping, fa * a.friction + fb * b.friction,
          fa * a.external + fb * b.external};
}

}  // namespace

CategoryWork SecondHalfSums::second_half_kick(double h) const {
  return combine(at_kick_start, h, along_kick, 0.5 * h);
}

CategoryWork SecondHalfSums::next_first_half_kick(double h, double h_next) const {
  return combine(at_kick_start, h_next, along_kick, h_next * (1.0 + 0.5 * h_next / h));
}

SecondHalfSums second_half_sums(const Model& model, const State& state, const BookedForces& booked,
                                double h) {
  struct Sums {
    WorkSums v, kick_start, dv;
    Sums& operator+=(const Sums& o) {
      v += o.v;
      kick_start += o.kick_start;
      dv += o.dv;
      return *this;
    }
  };
  const auto n = static_cast<long>(model.segments.size());
  const Sums s = sum_in_index_order<Sums>(n, [&](long i, Sums& sum) {
    const Vec3 vi = state.velocity[i], wi = state.angular_velocity[i];
    const Quat& q = state.orientation[i];
    const Vec3& inertia = model.segments.inertia_body[i];
    // The kick starts from the angular momentum at the drifted orientation: omega' = I(q)^-1 L,
    // not the omega of before the drift that the forces were computed with (at_velocity).
    const Vec3 w_start = q * Vec3((q.conjugate() * state.angular_momentum[i]).cwiseQuotient(inertia));
    const Vec3 dv = state.force[i] * (h / model.segments.mass[i]);
    const Vec3 dw = q * Vec3((q.conjugate() * (state.torque[i] * h)).cwiseQuotient(inertia));
    auto add = [&](const BookedForces::Category& c, double& at_v, double& start, double& along) {
      const double f_v = c.force[i].dot(vi);
      at_v += f_v + c.torque[i].dot(wi);
      start += f_v + c.torque[i].dot(w_start);
      along += c.force[i].dot(dv) + c.torque[i].dot(dw);
    };
    add(booked.damping, sum.v.damping, sum.kick_start.damping, sum.dv.damping);
    add(booked.friction, sum.v.friction, sum.kick_start.friction, sum.dv.friction);
    add(booked.external, sum.v.external, sum.kick_start.external, sum.dv.external);
  });
  SecondHalfSums r;
  r.at_velocity = {s.v.damping, s.v.friction, s.v.external};
  r.at_kick_start = {s.kick_start.damping, s.kick_start.friction, s.kick_start.external};
  r.along_kick = {s.dv.damping, s.dv.friction, s.dv.external};
  return r;
}

CategoryWork kick_work(const Model& model, const State& state, const BookedForces& booked, double h,
                       bool after_kick) {
  // dK of the file comment per category: F_c . (v_b + F h / (2 m)) h + T_c . (w_b + I^-1 T h / 2) h,
  // i.e. the category's force at the kick's mean velocity.
  const double before = after_kick ? -1.0 : 0.0;  // v_b = v + before * dv
  auto dv = [&](long i) { return Vec3(state.force[i] * (h / model.segments.mass[i])); };
  auto dw = [&](long i) {
    const Quat& q = state.orientation[i];
    return Vec3(q * Vec3((q.conjugate() * (state.torque[i] * h)).cwiseQuotient(model.segments.inertia_body[i])));
  };
  const CategoryWork rate = category_sums(
      model, booked, [&](long i) { return Vec3(state.velocity[i] + (before + 0.5) * dv(i)); },
      [&](long i) { return Vec3(state.angular_velocity[i] + (before + 0.5) * dw(i)); });
  return {rate.damping * h, rate.friction * h, rate.external * h};
}

}  // namespace stemsim
