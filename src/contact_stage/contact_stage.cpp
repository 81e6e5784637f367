#include "contact_stage/contact_stage.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include <fmt/format.h>

#include "core/parallel.hpp"
#include "contact_stage/axis_quadrature.hpp"
#include "collision/broadphase.hpp"
#include "contact_stage/contact_evaluation.hpp"
#include "contact_stage/contact_matrix.hpp"
#include "contact_stage/flat_region.hpp"
#include "contact_stage/plastic_work_ledger.hpp"
#include "collision/link_mesh_bvh.hpp"
#include "model/machine_model.hpp"
#include "model/simulation_unstable.hpp"

namespace stemsim {

namespace {

/// A candidate contact of segment a with machine link `link` (stem pairs are the broadphase's
/// SegmentPair list itself: 8 bytes per pair, their laws looked up only when they touch).
struct LinkContact {
  int a = -1;
  int link = -1;
  ContactLaws laws;
  int triangle_buffer = 0;                     // which triangles_by_thread_ buffer
  int triangles_begin = 0, triangles_end = 0;  // mesh candidates in that buffer
  FlatFootprint footprint;  // nothing within reach, one plane, or neither (from the rebuild)
};

class DemContactStage final : public ContactStage {
 public:
  explicit DemContactStage(const Model& model);
  ContactPower compute(const Model& model, State& state, StageTimer& timer, double dt,
                       BookedForces* booked = nullptr) override;
  void update_history(const Model& model, State& state) override;
  double plastic_work(const Model&, const State&) const override { return plastic_work_.total(); }
  double plastic_work_from_forces() const override {
    // The work the elastic normal forces absorbed less what they store: W_absorbed + E(0) -
    // E(t); E(0) is that of contacts overlapping at the start (a plate placed pressing the
    // stems). A cross-check of plastic_work(), which the law's curves give.
    return absorbed_elastic_work_ + initial_elastic_energy_ - stored_elastic_energy_;
  }
  const std::vector<LinkLoad>& link_loads() const override { return link_loads_; }
  const std::vector<Eigen::Isometry3d>& link_poses() const override { return link_poses_; }
  double residual_deformation(const Model& model, const State& state, int station) const override;
  const std::vector<double>& contact_lambda() const override { return contact_lambda_; }
  ContactHistory history() const override;
  void restore(const Model& model, State& state, const ContactHistory& history) override;
  void carry_stem_springs(const ContactHistory& history) override;
  void carry_grown(const ContactHistory& history) override;

 private:
  void update_machine(State& state);
  void rebuild_contacts(const Model& model, const State& state);
  void gather(const Model& model, State& state, ContactPower& power, BookedForces* booked);

  const ContactMatrix* matrix_ = nullptr;
  const MachineModel* machine_ = nullptr;
  std::unique_ptr<Broadphase> broadphase_;
  std::vector<std::unique_ptr<LinkMeshBvh>> link_bvh_;  // per link, null without a mesh
  std::vector<Eigen::Isometry3d> link_poses_;
  std::vector<Vec3> link_velocity_, link_spin_;
  std::vector<int> link_sensor_;  // per link: index into link_loads_, or -1
  std::vector<LinkLoad> link_loads_;
  // Per link: the stems' load of this compute and of the last one, with its poses then
  // (ContactPower::machine_work). A restored stage takes the last ones from the checkpoint
  // (ContactHistory); a grown one records them at its first compute, at dt = 0.
  std::vector<LinkLoad> link_totals_, previous_link_totals_;
  std::vector<Eigen::Isometry3d> previous_link_poses_;
  bool have_previous_links_ = false;
  double machine_work(double dt);

  // Contacts are numbered k: the stem pairs first (broadphase_->segment_pairs(), k < stem
  // count), then link_contacts_[k - stem count].
  std::size_t contact_count() const { return stem_contact_count_ + link_contacts_.size(); }
  std::vector<LinkContact> link_contacts_;
  std::size_t stem_contact_count_ = 0;
  // Candidate triangles of the link contacts, per rebuilding thread, valid until the next rebuild.
  std::vector<ThreadBuffer<std::vector<int>>> triangles_by_thread_;
  std::vector<SegmentAxis> axes_;  // per segment, this step
  // This step's result per contact: a flag (kNoContact, kForceFree: touching without force,
  // or kForcesIn + t: forces in thread t's forces_by_thread_[t] at slot_[k]). The forces are
  // stored only where they exist: 80 % of the candidates do not touch, most crushed stem pairs
  // touch inside their residual gaps, and a 100-byte result per candidate was the largest
  // array per segment (bench/README.md "Scale"). A contact's values do not depend on which thread
  // computed it, and the gather reads them by contact, so sums stay the same for any thread
  // count.
  struct ContactForces {
    Vec3 force_a, torque_a, torque_b;  // N, N m on a, and on the partner (its force is -force_a)
    double lambda;  // 1/s^2, stiffness x both bodies' mobility (adaptive steps)
    // The normal damping's and the friction's shares (ContactResult), for BookedForces.
    Vec3 damping_a, damping_torque_a, damping_torque_b;
    Vec3 friction_a, friction_torque_a, friction_torque_b;
  };
  static constexpr std::uint8_t kNoContact = 0, kForceFree = 1, kForcesIn = 2;
  static_assert(kMaxThreads <= 256 - kForcesIn, "a thread's tag must fit active_'s byte");
  std::vector<double> contact_lambda_;  // per segment (ContactStage::contact_lambda)
  std::vector<std::uint8_t> active_;
  std::vector<std::int32_t> slot_;
  std::vector<ThreadBuffer<std::vector<ContactForces>>> forces_by_thread_;
  const ContactForces* forces_of(std::size_t k) const {
    if (active_[k] < kForcesIn) return nullptr;
    return &forces_by_thread_[active_[k] - kForcesIn].items[static_cast<std::size_t>(slot_[k])];
  }
  // Per contact: the Cundall–Strack spring force it carries (N, world), kept across pair-list
  // rebuilds by the contact's key (segment a, partner segment or link).
  std::vector<Vec3> springs_;
  std::vector<std::uint8_t> through_;  // per link contact: the segment's axis is past the surface
  void report_pass_through(const Model& model, const State& state) const;
  std::vector<std::uint64_t> spring_keys_;  // contact_key of each contact of this list
  std::uint64_t contact_key(std::size_t k) const;
  void carry_springs(const std::vector<std::pair<std::uint64_t, Vec3>>& old_springs);
  // Power sums per block of kPowerBlock contacts, each summed in contact order, then the
  // blocks in block order: the same sums for any thread count, without a serial pass over
  // all results.
  static constexpr long kPowerBlock = 256;
  static constexpr long kPrefetchAhead = 8;  // contacts
  std::vector<ContactPower> block_power_;
  std::vector<ThreadBuffer<HistoryWrites>> history_by_thread_;  // this step's candidates and points
  std::vector<int> seg_offsets_, seg_entries_;  // per segment: 2 * contact + side
  std::vector<std::uint8_t> reached_;  // per station: an own run's candidate this step (apply_history)
  double absorbed_elastic_work_ = 0.0;  // J, work absorbed by elastic normal forces
  double stored_elastic_energy_ = 0.0;  // J, now
  double initial_elastic_energy_ = 0.0;  // J, at the first compute (the initial state)
  bool computed_ = false;                // compute() has run: initial_elastic_energy_ is set
  PlasticWorkLedger plastic_work_;       // from the laws' curves
  int history_threads_ = 0;              // threads of the last compute (history_by_thread_ in use)
  // The positions and link poses the pair list was built from (checkpoints rebuild it).
  std::vector<Vec3> rebuild_position_;
  std::vector<Quat> rebuild_orientation_;
  std::vector<Eigen::Isometry3d> rebuild_link_poses_;
};

DemContactStage::DemContactStage(const Model& model) {
  matrix_ = model.contacts.get();
  machine_ = model.machine.get();
  std::vector<std::pair<Vec3, Vec3>> link_boxes;
  if (machine_) {
    const std::size_t links = machine_->description.links.size();
    link_bvh_.resize(links);
    link_sensor_.assign(links, -1);
    for (std::size_t l = 0; l < links; ++l) {
      const auto& mesh = machine_->link_mesh[l];
      if (mesh && mesh->triangle_count() > 0) {
        link_bvh_[l] = std::make_unique<LinkMeshBvh>(mesh);
        link_boxes.emplace_back(mesh->local_aabb().lo, mesh->local_aabb().hi);
      } else {
        link_boxes.emplace_back(Vec3::Constant(1.0), Vec3::Constant(-1.0));
      }
    }
    for (std::size_t k = 0; k < machine_->moving_links.size(); ++k) {
      link_sensor_[machine_->moving_links[k]] = static_cast<int>(k);
    }
    link_loads_.assign(machine_->moving_links.size(), LinkLoad{});
  }
  broadphase_ = std::make_unique<Broadphase>(model, std::move(link_boxes), verlet_skin(model));
}

void DemContactStage::update_machine(State& state) {
  if (!machine_) return;
  // Motions follow their own clock (phases may hold them: State::motion_time).
  machine_->joint_state(state.motion_time, state.machine_position, state.machine_velocity);
  if (!state.motions_running)
    std::fill(state.machine_velocity.begin(), state.machine_velocity.end(), 0.0);
  link_poses_ = machine_->description.link_poses(state.machine_position);
  machine_->description.link_velocities(state.machine_position, state.machine_velocity,
                                        link_velocity_, link_spin_);
}

std::uint64_t DemContactStage::contact_key(std::size_t k) const {
  // Stem pairs (a, b) and link contacts (a, link): partner ids kept apart by the top bit.
  if (k < stem_contact_count_) {
    const SegmentPair& p = broadphase_->segment_pairs()[k];
    return (static_cast<std::uint64_t>(p.a) << 32) | static_cast<std::uint32_t>(p.b);
  }
  const LinkContact& c = link_contacts_[k - stem_contact_count_];
  return (static_cast<std::uint64_t>(c.a) << 32) | (0x80000000u | static_cast<std::uint32_t>(c.link));
}

void DemContactStage::carry_springs(const std::vector<std::pair<std::uint64_t, Vec3>>& old_springs) {
  springs_.assign(contact_count(), Vec3::Zero());
  if (old_springs.empty()) return;
  const auto n = static_cast<long>(contact_count());
  parallel_for(n, [&](long k) {
    const std::uint64_t key = contact_key(static_cast<std::size_t>(k));
    const auto it = std::lower_bound(old_springs.begin(), old_springs.end(), key,
                                     [](const auto& e, std::uint64_t x) { return e.first < x; });
    if (it != old_springs.end() && it->first == key) springs_[k] = it->second;
  });
}

void DemContactStage::rebuild_contacts(const Model& model, const State& state) {
  const auto& seg = model.segments;
  // The springs the old list carries, by key (the old pair list is gone once the broadphase
  // has rebuilt, so the stem pairs' keys were kept at the last compute).
  std::vector<std::pair<std::uint64_t, Vec3>> old_springs;
  for (std::size_t k = 0; k < springs_.size() && k < spring_keys_.size(); ++k)
    if (springs_[k] != Vec3::Zero()) old_springs.emplace_back(spring_keys_[k], springs_[k]);
  std::sort(old_springs.begin(), old_springs.end(),
            [](const auto& x, const auto& y) { return x.first < y.first; });
  link_contacts_.clear();
  // Stem pairs: the broadphase's list as it is (a pair whose matrix entry has no law is
  // skipped where it touches).
  const std::vector<SegmentPair>& pairs = broadphase_->segment_pairs();
  stem_contact_count_ = matrix_ ? pairs.size() : 0;
  if (matrix_) {
    // Link pairs with their candidate triangles near the segment, grown by the skin: until the
    // next rebuild the segment and the link each move less than half the skin, so the list
    // stays complete. Each thread keeps the triangles of its contacts in its own buffer.
    const auto& link_pairs = broadphase_->link_pairs();
    triangles_by_thread_.resize(
        std::max<std::size_t>(triangles_by_thread_.size(), omp_get_max_threads()));
    for (auto& t : triangles_by_thread_) t.items.clear();
    append_in_index_order<LinkContact>(
        static_cast<long>(link_pairs.size()),
        [&](long k, std::vector<LinkContact>& out) {
          const SegmentLinkPair& p = link_pairs[k];
          if (!link_bvh_[p.link]) return;
          LinkContact c;
          c.a = p.segment;
          c.link = p.link;
          c.laws = link_laws(model, *matrix_, p.segment, p.link);
          if (!c.laws.a->law) return;
          thread_local std::vector<int> found;
          const Eigen::Isometry3d local_T_world = link_poses_[p.link].inverse();
          const Vec3 half = state.orientation[p.segment] * Vec3(seg.half_length[p.segment], 0, 0);
          const Vec3 e0 = local_T_world * (state.position[p.segment] - half);
          const Vec3 e1 = local_T_world * (state.position[p.segment] + half);
          const Vec3 r = Vec3::Constant(seg.radius[p.segment] + broadphase_->skin());
          link_bvh_[p.link]->candidates(e0.cwiseMin(e1) - r, e0.cwiseMax(e1) + r, found);
          if (found.empty()) return;
          c.triangle_buffer = omp_get_thread_num();
          std::vector<int>& buffer = triangles_by_thread_[c.triangle_buffer].items;
          c.triangles_begin = static_cast<int>(buffer.size());
          buffer.insert(buffer.end(), found.begin(), found.end());
          c.triangles_end = static_cast<int>(buffer.size());
          c.footprint = flat_footprint(link_bvh_[p.link]->mesh(), e0, e1, seg.radius[p.segment],
                                       broadphase_->skin(), found);
          out.push_back(c);
        },
        link_contacts_, kParallelMinItems / 8);
  }
  // Per-segment rows of the contacts touching it (2 * contact + side), in contact order: each
  // thread places a contiguous block of contacts (deterministic gather).
  const auto count = static_cast<long>(contact_count());
  const auto stem_count = static_cast<long>(stem_contact_count_);
  const int threads = count >= kParallelMinItems ? omp_get_max_threads() : 1;
  bucket_by_key(
      static_cast<long>(seg.size()), threads,
      [&](int t, auto&& put) {
        const auto [first, last] = thread_block(count, threads, t);
        for (long k = first; k < std::min(last, stem_count); ++k) {
          put(pairs[k].a, static_cast<int>(2 * k));
          put(pairs[k].b, static_cast<int>(2 * k + 1));
        }
        for (long k = std::max(first, stem_count); k < last; ++k)
          put(link_contacts_[k - stem_count].a, static_cast<int>(2 * k));
      },
      seg_offsets_, seg_entries_);
  active_.resize(contact_count());
  slot_.resize(contact_count());
  carry_springs(old_springs);
  through_.assign(link_contacts_.size(), 0);
  spring_keys_.resize(contact_count());
  for (std::size_t k = 0; k < contact_count(); ++k) spring_keys_[k] = contact_key(k);
  rebuild_position_ = state.position;
  rebuild_orientation_ = state.orientation;
  rebuild_link_poses_ = link_poses_;
}

ContactHistory DemContactStage::history() const {
  ContactHistory h;
  h.built = computed_;
  h.rebuild_position = rebuild_position_;
  h.rebuild_orientation = rebuild_orientation_;
  h.rebuild_link_poses = rebuild_link_poses_;
  h.spring_keys = spring_keys_;
  h.springs = springs_;
  h.absorbed_elastic_work = absorbed_elastic_work_;
  h.stored_elastic_energy = stored_elastic_energy_;
  h.initial_elastic_energy = initial_elastic_energy_;
  h.plastic_work = plastic_work_.total();
  if (have_previous_links_) {
    for (const LinkLoad& l : previous_link_totals_) {
      h.link_forces.push_back(l.force);
      h.link_torques.push_back(l.torque);
    }
    h.link_poses = previous_link_poses_;
  }
  return h;
}

void DemContactStage::restore(const Model& model, State& state, const ContactHistory& h) {
  if (h.built) {
    // The list from the positions it was built from: the broadphase is fresh, so its first
    // update rebuilds; candidate triangles are found from the same segment and link poses.
    State at_rebuild;
    at_rebuild.position = h.rebuild_position;
    at_rebuild.orientation = h.rebuild_orientation;
    link_poses_ = h.rebuild_link_poses;
    springs_.clear();
    spring_keys_.clear();
    broadphase_->update(model, at_rebuild, link_poses_);
    rebuild_contacts(model, at_rebuild);
    if (spring_keys_ != h.spring_keys || h.springs.size() != spring_keys_.size()) {
      throw std::runtime_error(fmt::format(
          "the contact list rebuilt from the checkpoint ({} contacts) differs from the saved one "
          "({} contacts)", spring_keys_.size(), h.spring_keys.size()));
    }
    springs_ = h.springs;
  }
  absorbed_elastic_work_ = h.absorbed_elastic_work;
  stored_elastic_energy_ = h.stored_elastic_energy;
  initial_elastic_energy_ = h.initial_elastic_energy;
  plastic_work_.restore_total(h.plastic_work);
  computed_ = h.built;
  // The loads and poses of the last compute before the checkpoint, for the next step's machine
  // work (a resumed run computes no forces before its first step).
  const std::size_t links = machine_ ? machine_->description.links.size() : 0;
  have_previous_links_ = links > 0 && h.link_forces.size() == links && h.link_torques.size() == links &&
                         h.link_poses.size() == links;
  if (have_previous_links_) {
    previous_link_totals_.assign(links, LinkLoad{});
    for (std::size_t l = 0; l < links; ++l) previous_link_totals_[l] = {h.link_forces[l], h.link_torques[l]};
    previous_link_poses_ = h.link_poses;
  }
  update_machine(state);  // link poses and velocities of now (a pure function of the time)
}

void DemContactStage::carry_stem_springs(const ContactHistory& h) {
  // rebuild_contacts carries springs_ by spring_keys_ into the new list.
  springs_.clear();
  spring_keys_.clear();
  for (std::size_t k = 0; k < h.spring_keys.size() && k < h.springs.size(); ++k) {
    if (!ContactHistory::is_stem_pair(h.spring_keys[k])) continue;
    spring_keys_.push_back(h.spring_keys[k]);
    springs_.push_back(h.springs[k]);
  }
}

void DemContactStage::carry_grown(const ContactHistory& h) {
  // Appended stems keep the segment ids of the old ones, so every key still names its pair.
  spring_keys_ = h.spring_keys;
  springs_ = h.springs;
  absorbed_elastic_work_ = h.absorbed_elastic_work;
  stored_elastic_energy_ = h.stored_elastic_energy;
  initial_elastic_energy_ = h.initial_elastic_energy;
  plastic_work_.restore_total(h.plastic_work);
  computed_ = h.built;
}

ContactPower DemContactStage::compute(const Model& model, State& state, StageTimer& timer,
                                      double dt, BookedForces* booked) {
  ContactPower power;
  timer.time(Stage::Machine, [&] { update_machine(state); });
  timer.time(Stage::Broadphase, [&] {
    if (broadphase_->update(model, state, link_poses_)) rebuild_contacts(model, state);
  });
  timer.time(Stage::Narrowphase, [&] {
    compute_segment_axes(model, state, axes_);
    const auto count = static_cast<long>(contact_count());
    const auto stem_count = static_cast<long>(stem_contact_count_);
    const std::vector<SegmentPair>& pairs = broadphase_->segment_pairs();
    const long blocks = (count + kPowerBlock - 1) / kPowerBlock;
    block_power_.assign(static_cast<std::size_t>(blocks), ContactPower{});
    const int threads = count >= 256 ? omp_get_max_threads() : 1;
    const bool adaptive = model.adaptive_time_step;
    history_by_thread_.resize(std::max<std::size_t>(history_by_thread_.size(), threads));
    for (auto& h : history_by_thread_) h.items.clear();
    history_threads_ = threads;
    if (threads > kMaxThreads)  // choose_threads and --threads keep to it (app/thread_choice.hpp)
      throw std::logic_error(fmt::format("at most {} threads (got {})", kMaxThreads, threads));
    forces_by_thread_.resize(std::max<std::size_t>(forces_by_thread_.size(), threads));
    for (auto& f : forces_by_thread_) f.items.clear();
    parallel_region(threads, [&] {
      // One quadrature per thread for the whole run: its 256 points (40 kB) constructed every
      // step cost a tenth of a 10-segment step. Every contact overwrites what it reads.
      thread_local AxisQuadrature q;
      ContactResult r;
      const int thread = omp_get_thread_num();
      HistoryWrites& history = history_by_thread_[thread].items;
      std::vector<ContactForces>& forces = forces_by_thread_[thread].items;
#pragma omp for schedule(dynamic, 1)
      for (long block = 0; block < blocks; ++block) {
        ContactPower sums;
        for (long k = block * kPowerBlock; k < std::min(count, (block + 1) * kPowerBlock); ++k) {
          active_[k] = kNoContact;
          PartnerMotion partner;
          int a = -1, link = -1;
          ContactLaws laws;
          if (k < stem_count) {
            const SegmentPair& p = pairs[k];
            // The partner's axis and station history are random accesses (pairs are in the
            // order of a): ask for them a few pairs ahead.
            if (k + kPrefetchAhead < stem_count) {
              const int ahead = pairs[k + kPrefetchAhead].b;
              __builtin_prefetch(&axes_[ahead]);
              __builtin_prefetch(&state.d_max[static_cast<std::size_t>(ahead) * model.stations_per_segment]);
            }
            stem_pair_quadrature(model, axes_, p.a, p.b, q);
            laws = stem_pair_laws(model, *matrix_, p.a, p.b);
            if (q.count == 0 || !laws.a->law || !laws.b->law) {
              springs_[k] = Vec3::Zero();  // no contact: its friction history ends
              continue;
            }
            a = p.a;
            partner.reference = state.position[p.b];
            partner.velocity = state.velocity[p.b];
            partner.angular_velocity = state.angular_velocity[p.b];
            partner.mass = model.segments.mass[p.b];
          } else {
            const LinkContact& c = link_contacts_[k - stem_count];
            a = c.a;
            link = c.link;
            laws = c.laws;
            const Eigen::Isometry3d& pose = link_poses_[c.link];
            const std::vector<int>& buffer = triangles_by_thread_[c.triangle_buffer].items;
            const std::span<const int> triangles(buffer.data() + c.triangles_begin,
                                                 buffer.data() + c.triangles_end);
            mesh_quadrature(model, axes_[c.a], c.a, link_bvh_[c.link]->mesh(), pose, triangles, q,
                            &c.footprint);
            // The axis itself past the surface: the stem went through the part.
            if (q.deepest > model.segments.radius[c.a]) through_[k - stem_count] = 1;
            partner.reference = pose.translation();
            partner.velocity = link_velocity_[c.link];
            partner.angular_velocity = link_spin_[c.link];
            partner.mass = 0.0;
          }
          const std::size_t points_before = history.points.size();
          evaluate_contact(model, state, a, partner, laws, q, dt, &springs_[k], r, history);
          for (std::size_t i = points_before; i < history.points.size(); ++i)
            history.points[i].block = static_cast<std::int32_t>(block);
          sums.elastic_energy += r.elastic_energy;
          if (!r.active) continue;
          // Forces in this thread's list, or active without force (nothing to gather).
          active_[k] = r.force_free ? kForceFree : static_cast<std::uint8_t>(kForcesIn + thread);
          if (!r.force_free) {
            double lambda = 0.0;
            if (adaptive) {
              const auto& mobility = model.step_bounds.mobility;
              lambda = r.stiffness * (mobility[a] + (link < 0 ? mobility[pairs[k].b] : 0.0));
            }
            slot_[k] = static_cast<std::int32_t>(forces.size());
            forces.push_back({r.force_a, r.torque_a, r.torque_b, lambda, r.damping_force_a,
                              r.damping_torque_a, r.damping_torque_b, r.friction_force_a,
                              r.friction_torque_a, r.friction_torque_b});
          }
          ++sums.contact_count;
          sums.elastic_absorbed += r.elastic_power;
          sums.damping += r.damping_power;
          sums.friction += r.friction_power;
          sums.tangential_energy += r.tangential_energy;
        }
        block_power_[block] = sums;
      }
        });
    gather(model, state, power, booked);
  });
  if (machine_) power.machine_work = machine_work(dt);
  report_pass_through(model, state);
  absorbed_elastic_work_ += power.elastic_absorbed * dt;
  stored_elastic_energy_ = power.elastic_energy;
  if (!computed_) initial_elastic_energy_ = power.elastic_energy;
  computed_ = true;
  return power;
}

void DemContactStage::report_pass_through(const Model& model, const State& state) const {
  for (std::size_t i = 0; i < through_.size(); ++i) {
    if (!through_[i]) continue;
    const LinkContact& c = link_contacts_[i];
    const int stem = model.segments.stem[c.a];
    throw SimulationUnstable(
        state.time, c.a,
        fmt::format("a stem went through a machine part at t = {:.6g} s: stem {} segment {} has its "
                    "axis past the surface of link '{}' (a contact deformation larger than the "
                    "stem's radius {:.4g} mm); the part moved faster or pressed harder than the "
                    "contact law can hold (time step {:.4g} s)",
                    state.time, stem, model.segments.index_in_stem[c.a],
                    machine_->description.links[c.link].name, 1e3 * model.segments.radius[c.a],
                    state.time_step));
  }
}

void DemContactStage::gather(const Model& model, State& state, ContactPower& power,
                             BookedForces* booked) {
  const auto n = static_cast<long>(model.segments.size());
  const bool adaptive = model.adaptive_time_step;
  if (adaptive) contact_lambda_.resize(model.segments.size());
  parallel_for(n, [&](long s) {
    Vec3 f = Vec3::Zero(), t = Vec3::Zero();
    Vec3 fd = Vec3::Zero(), td = Vec3::Zero(), ff = Vec3::Zero(), tf = Vec3::Zero();
    double lambda = 0.0;
    for (int e = seg_offsets_[s]; e < seg_offsets_[s + 1]; ++e) {
      const int k = seg_entries_[e] / 2;
      const ContactForces* r = forces_of(static_cast<std::size_t>(k));
      if (!r) continue;
      lambda += r->lambda;
      if (seg_entries_[e] % 2 == 0) {
        f += r->force_a;
        t += r->torque_a;
        fd += r->damping_a;
        td += r->damping_torque_a;
        ff += r->friction_a;
        tf += r->friction_torque_a;
      } else {
        f -= r->force_a;  // Newton's third law: the partner's force
        t += r->torque_b;
        fd -= r->damping_a;
        td += r->damping_torque_b;
        ff -= r->friction_a;
        tf += r->friction_torque_b;
      }
    }
    state.force[s] += f;
    state.torque[s] += t;
    if (adaptive) contact_lambda_[s] = lambda;
    if (booked != nullptr) {
      booked->damping.force[s] += fd;
      booked->damping.torque[s] += td;
      booked->friction.force[s] += ff;
      booked->friction.torque[s] += tf;
    }
  });
  for (const ContactPower& b : block_power_) {
    power.elastic_energy += b.elastic_energy;
    power.contact_count += b.contact_count;
    power.elastic_absorbed += b.elastic_absorbed;
    power.damping += b.damping;
    power.friction += b.friction;
    power.tangential_energy += b.tangential_energy;
  }
  // The stems' load on every link (the moving ones' are their load cells), in contact order.
  link_totals_.assign(link_poses_.size(), LinkLoad{});
  for (std::size_t k = stem_contact_count_; k < contact_count(); ++k) {
    const ContactForces* r = forces_of(k);
    if (!r) continue;
    LinkLoad& total = link_totals_[static_cast<std::size_t>(link_contacts_[k - stem_contact_count_].link)];
    total.force -= r->force_a;
    total.torque += r->torque_b;
  }
  for (std::size_t l = 0; l < link_totals_.size(); ++l)
    if (link_sensor_[l] >= 0) link_loads_[static_cast<std::size_t>(link_sensor_[l])] = link_totals_[l];
}

double DemContactStage::machine_work(double dt) {
  double work = 0.0;  // J
  if (have_previous_links_ && dt > 0.0) {
    for (std::size_t l = 0; l < link_totals_.size(); ++l) {
      const Eigen::Isometry3d& now = link_poses_[l];
      const Eigen::Isometry3d& before = previous_link_poses_[l];
      const Vec3 shift = now.translation() - before.translation();  // m
      const Eigen::AngleAxisd turn(Mat3(now.linear() * before.linear().transpose()));
      const Vec3 theta = turn.angle() * turn.axis();  // rad, world
      if (shift.isZero(0.0) && theta.isZero(0.0)) continue;
      const LinkLoad& a = previous_link_totals_[l];
      const LinkLoad& b = link_totals_[l];
      work -= 0.5 * (a.force + b.force).dot(shift) + 0.5 * (a.torque + b.torque).dot(theta);
    }
  }
  previous_link_totals_ = link_totals_;
  previous_link_poses_ = link_poses_;
  have_previous_links_ = true;
  return work;
}

void DemContactStage::update_history(const Model& model, State& state) {
  std::vector<const std::vector<HistoryCandidate>*> lists;
  std::vector<const std::vector<PlasticPoint>*> points;
  for (int t = 0; t < history_threads_; ++t) {
    lists.push_back(&history_by_thread_[static_cast<std::size_t>(t)].items.candidates);
    points.push_back(&history_by_thread_[static_cast<std::size_t>(t)].items.points);
  }
  // Each thread raises the stations of its own range, reading every thread's candidates.
  std::size_t candidates = 0;
  for (const auto* list : lists) candidates += list->size();
  const auto stations = static_cast<long>(state.d_max.size());
  const int threads = candidates >= static_cast<std::size_t>(kParallelMinItems) ? omp_get_max_threads() : 1;
  reached_.resize(state.d_max.size());
  parallel_region(threads, [&] {
    const auto [first, last] = thread_block(stations, omp_get_num_threads(), omp_get_thread_num());
    apply_history(lists, state, static_cast<int>(first), static_cast<int>(last), reached_);
  });
  plastic_work_.add_points(model, state, points, block_power_.size());  // after the raise
}

double DemContactStage::residual_deformation(const Model& model, const State& state,
                                             int station) const {
  const int partner = state.d_max_partner[station];
  if (partner < 0 || !matrix_) return 0.0;
  const int stem = model.segments.stem[station / model.stations_per_segment];
  const PairLaw& pl = matrix_->law(stem, partner);
  if (const auto* plastic = std::get_if<PlasticLaw>(pl.law.get())) {
    return plastic->curves(state.damaged[station] != 0).residual(state.d_max[station]);
  }
  return 0.0;
}

}  // namespace

std::unique_ptr<ContactStage> make_contact_stage(const Model& model) {
  if (!model.contacts && !model.machine) return nullptr;
  return std::make_unique<DemContactStage>(model);
}

}  // namespace stemsim
