#include "own_narrowphase.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <memory>

#include "contact_stage/axis_quadrature.hpp"
#include "contact_stage/contact_evaluation.hpp"
#include "collision/link_mesh_bvh.hpp"
#include "model/machine_model.hpp"

namespace stemsim::bench {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// Link poses, velocities and BVHs at this state, as DemContactStage::update_machine does.
struct MachineFrame {
  std::vector<Eigen::Isometry3d> poses;
  std::vector<Vec3> velocity, spin;                // m/s, rad/s
  std::vector<std::unique_ptr<LinkMeshBvh>> bvh;   // per link, null without a mesh
  std::vector<std::pair<Vec3, Vec3>> local_boxes;  // per link, empty box without a mesh

  MachineFrame(const Model& model, const State& state) {
    const MachineModel* machine = model.machine.get();
    if (!machine) return;
    std::vector<double> q, qdot;
    machine->joint_state(state.time, q, qdot);
    poses = machine->description.link_poses(q);
    machine->description.link_velocities(q, qdot, velocity, spin);
    for (const auto& mesh : machine->link_mesh) {
      if (mesh && mesh->triangle_count() > 0) {
        bvh.push_back(std::make_unique<LinkMeshBvh>(mesh));
        local_boxes.emplace_back(mesh->local_aabb().lo, mesh->local_aabb().hi);
      } else {
        bvh.push_back(nullptr);
        local_boxes.emplace_back(Vec3::Constant(1.0), Vec3::Constant(-1.0));
      }
    }
  }
};

}  // namespace

CandidatePairs candidate_pairs(const Model& model, const State& state) {
  CandidatePairs out;
  const MachineFrame frame(model, state);
  out.skin = verlet_skin(model);  // as DemContactStage
  Broadphase broadphase(model, frame.local_boxes, out.skin);
  const auto t0 = Clock::now();
  broadphase.update(model, state, frame.poses);
  out.seconds = seconds_since(t0);
  out.stem_pairs = broadphase.segment_pairs();
  for (const SegmentLinkPair& p : broadphase.link_pairs()) {
    if (frame.bvh[p.link]) out.link_pairs.push_back(p);
  }
  return out;
}

OwnNarrowphaseTiming time_own_narrowphase(const Model& model, const State& state,
                                          const ContactMatrix& matrix, const CandidatePairs& pairs,
                                          int repeats) {
  const MachineFrame frame(model, state);
  const double dt = model.time_step;
  AxisQuadrature q;
  ContactResult result;
  HistoryWrites history;
  std::vector<int> triangles;
  // Segment axes, once per step in the contact stage (a per-segment cost, not per pair).
  std::vector<SegmentAxis> axes;
  compute_segment_axes(model, state, axes);
  OwnNarrowphaseTiming out;
  out.stem.pairs = static_cast<long>(pairs.stem_pairs.size());
  out.mesh.pairs = static_cast<long>(pairs.link_pairs.size());

  // The per-pair body of DemContactStage::compute, split into geometry and law.
  auto stem_pair = [&](const SegmentPair& p, bool with_law) {
    stem_pair_quadrature(model, axes, p.a, p.b, q);
    if (!with_law || q.count == 0) return q.count > 0;  // as the stage: no law without points
    PartnerMotion partner;
    partner.reference = state.position[p.b];
    partner.velocity = state.velocity[p.b];
    partner.angular_velocity = state.angular_velocity[p.b];
    partner.mass = model.segments.mass[p.b];
    history.clear();
    Vec3 spring = Vec3::Zero();  // a contact without friction history (its first step)
    evaluate_contact(model, state, p.a, partner, stem_pair_laws(model, matrix, p.a, p.b), q, dt,
                     &spring, result, history);
    return result.active;
  };
  auto mesh_pair = [&](const SegmentLinkPair& p, bool with_law) {
    const Eigen::Isometry3d& pose = frame.poses[p.link];
    const Eigen::Isometry3d local_T_world = pose.inverse();
    const Vec3 half =
        state.orientation[p.segment] * Vec3(model.segments.half_length[p.segment], 0, 0);
    const Vec3 e0 = local_T_world * (state.position[p.segment] - half);
    const Vec3 e1 = local_T_world * (state.position[p.segment] + half);
    const Vec3 r = Vec3::Constant(model.segments.radius[p.segment] * 1.01);
    frame.bvh[p.link]->candidates(e0.cwiseMin(e1) - r, e0.cwiseMax(e1) + r, triangles);
    mesh_quadrature(model, axes[p.segment], p.segment, frame.bvh[p.link]->mesh(), pose, triangles, q);
    if (!with_law) return q.count > 0;
    PartnerMotion partner;
    partner.reference = pose.translation();
    partner.velocity = frame.velocity[p.link];
    partner.angular_velocity = frame.spin[p.link];
    history.clear();
    Vec3 spring = Vec3::Zero();
    evaluate_contact(model, state, p.segment, partner, link_laws(model, matrix, p.segment, p.link),
                     q, dt, &spring, result, history);
    return result.active;
  };

  auto best_pass = [&](auto&& pass) {
    double best = std::numeric_limits<double>::infinity();
    long count = 0;
    for (int r = 0; r < repeats; ++r) {
      const auto t0 = Clock::now();
      count = pass();
      best = std::min(best, seconds_since(t0));
    }
    return std::pair{best, count};
  };
  auto per_pair_ns = [](double s, long n) { return n > 0 ? 1e9 * s / n : 0.0; };

  for (const bool with_law : {false, true}) {
    const auto [ts, stem_active] = best_pass([&] {
      long active = 0;
      for (const SegmentPair& p : pairs.stem_pairs) active += stem_pair(p, with_law);
      return active;
    });
    const auto [tm, mesh_active] = best_pass([&] {
      long active = 0;
      for (const SegmentLinkPair& p : pairs.link_pairs) active += mesh_pair(p, with_law);
      return active;
    });
    (with_law ? out.stem.total_ns : out.stem.geometry_ns) = per_pair_ns(ts, out.stem.pairs);
    (with_law ? out.mesh.total_ns : out.mesh.geometry_ns) = per_pair_ns(tm, out.mesh.pairs);
    if (with_law) {
      out.stem.active = stem_active;
      out.mesh.active = mesh_active;
    }
  }
  return out;
}

}  // namespace stemsim::bench
