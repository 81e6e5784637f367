// stemsim_bench (bench/README.md): a bed of 20,000 wheat-stem segments, settled in the bench
// box and pressed by its top plate. Prints segment-steps per second of the whole step and of
// each stage for 1 and 2 threads, our narrowphase per pair (plastic and linear law) against
// Bullet's own on the same pairs, and ends with one line per thread count:
//   segment-steps/s=<number> threads=<n> segments=<n>
#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <string>
#include <variant>
#include <vector>

#include "bench_scene.hpp"
#include "broadphase_probe.hpp"
#include "bullet_narrowphase.hpp"
#include "own_narrowphase.hpp"
#include "scenario/scenario_reader.hpp"
#include "model/machine_model.hpp"
#include "sim/simulation.hpp"
#include "stage_figures.hpp"

using namespace stemsim;
using namespace stemsim::bench;

namespace {

/// Rounds of the paired own / Bullet narrowphase timing (odd: the median is one round's).
constexpr int kRatioRounds = 3;

struct Options {
  int stems = 0;      // 0 = as in bench-box.yaml (2000)
  long settle = 2400;  // steps before timing (gravity + plate; 0.053 s at mass scaling 1e4)
  long steps = 40;    // timed steps per thread count (~15 pair-list rebuilds)
  int repeats = 5;    // passes of the frozen-configuration narrowphase timings
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    const char* v = argv[i + 1];
    if (key == "--stems")
      o.stems = std::atoi(v);
    else if (key == "--settle")
      o.settle = std::atol(v);
    else if (key == "--steps")
      o.steps = std::atol(v);
    else if (key == "--repeats")
      o.repeats = std::atoi(v);
    else {
      fmt::print(stderr,
                 "usage: stemsim_bench [--stems N] [--settle N] [--steps N] [--repeats N]\n");
      std::exit(2);
    }
  }
  return o;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void print_bed(const char* label, const Simulation& sim) {
  const State& s = sim.state();
  const int plate = sim.model().machine->description.find_link("plate");
  double z_top = 0.0, z_mean = 0.0, v_max = 0.0;
  for (std::size_t i = 0; i < s.position.size(); ++i) {
    z_top = std::max(z_top, s.position[i].z());
    z_mean += s.position[i].z();
    v_max = std::max(v_max, s.velocity[i].norm());
  }
  z_mean /= std::max<std::size_t>(1, s.position.size());
  const double plate_force = sim.link_loads().empty() ? 0.0 : sim.link_loads()[0].force.z();
  fmt::print(
      "{}: t {:.4f} s, plate at {:.4f} m, bed top {:.4f} m, mean z {:.4f} m, "
      "v_max {:.3g} m/s, plate force {:.4g} N\n",
      label, s.time, sim.link_poses()[plate].translation().z(), z_top, z_mean, v_max, plate_force);
}

void print_own(const char* law, const OwnNarrowphaseTiming& t) {
  fmt::print(
      "  ours, {} law: stem pairs {:.1f} ns/pair ({:.1f} geometry + {:.1f} law), "
      "{:.1f} ns/active contact ({} of {} active)\n",
      law, t.stem.total_ns, t.stem.geometry_ns, t.stem.total_ns - t.stem.geometry_ns,
      t.stem.total_ns_per_active(), t.stem.active, t.stem.pairs);
  fmt::print(
      "  ours, {} law: mesh pairs {:.1f} ns/pair ({:.1f} geometry + {:.1f} law), "
      "{:.1f} ns/active contact ({} of {} active)\n",
      law, t.mesh.total_ns, t.mesh.geometry_ns, t.mesh.total_ns - t.mesh.geometry_ns,
      t.mesh.total_ns_per_active(), t.mesh.active, t.mesh.pairs);
}

void print_bullet(const char* kind, const BulletKindTiming& b, double ours_ns) {
  fmt::print(
      "  bullet, {} pairs: {} pairs, {:.1f} ns/pair steady ({:.1f} first call), "
      "{} touching manifolds, {} points; updateAabbs {:.2f} ms, pair pass {:.2f} ms; "
      "bullet / ours (geometry + law) = {:.2f}\n",
      kind, b.pairs, b.ns_per_pair(), b.first_ns_per_pair(), b.touching, b.contact_points,
      1e3 * b.update_aabbs_s, 1e3 * b.pair_pass_s, ours_ns > 0.0 ? b.ns_per_pair() / ours_ns : 0.0);
}

}  // namespace

int main(int argc, char** argv) {
  const Options opt = parse(argc, argv);
  const auto start = std::chrono::steady_clock::now();
  const std::string yaml = STEMSIM_BENCH_YAML;

  // 1. The bed: random fill in the box (plastic laws as shipped).
  BenchScene scene = load_bench_scene(yaml, LawChoice::Plastic, opt.stems);
  const std::shared_ptr<const Model> model = scene.built.model;
  const long segments = static_cast<long>(model->segments.size());
  fmt::print(
      "bed: {} stems, {} segments, built in {:.2f} s; time step {:.4g} s "
      "(stable limit {:.4g} s), mass scaling {:g}\n",
      model->stems.size(), segments, seconds_since(start), model->time_step, model->time_step_limit,
      model->mass_scaling);

  // 2. Settle under gravity while the plate comes down (2 threads, untimed).
  // On a shared machine two threads can be slower than one (a descheduled thread stalls
  // every barrier): settle with whichever count the first steps show to be faster.
  const auto settle_start = std::chrono::steady_clock::now();
  State pressed_start;
  {
    Simulation sim(model, scene.built.state);
    const long probe = std::min<long>(10, opt.settle / 4);
    double probe_seconds[3] = {0.0, 0.0, 0.0};
    for (int threads : {1, 2}) {
      omp_set_num_threads(threads);
      const auto t0 = std::chrono::steady_clock::now();
      for (long i = 0; i < probe; ++i) sim.step();
      probe_seconds[threads] = seconds_since(t0);
    }
    const int settle_threads = probe_seconds[2] < probe_seconds[1] ? 2 : 1;
    omp_set_num_threads(settle_threads);
    for (long i = 2 * probe; i < opt.settle; ++i) sim.step();
    fmt::print("settling with {} thread(s) ({} steps: {:.0f} ms/step on 1 thread, {:.0f} on 2)\n",
               settle_threads, probe, 1e3 * probe_seconds[1] / std::max<long>(1, probe),
               1e3 * probe_seconds[2] / std::max<long>(1, probe));
    print_bed("settled", sim);
    pressed_start = sim.state();
  }
  fmt::print("settling: {} steps in {:.1f} s\n", opt.settle, seconds_since(settle_start));

  // 3. Whole step and stages, 1 and 2 threads, from the same state.
  fmt::print("whole step and stages (wall time; sim.timer() stages):\n");
  State pressed_end;
  const StageFigures one = time_steps(model, pressed_start, 1, 2, opt.steps, nullptr);
  print_stage_table(one);
  const StageFigures two = time_steps(model, pressed_start, 2, 2, opt.steps, &pressed_end);
  print_stage_table(two);

  // 4. Narrowphase per pair on the frozen pressed configuration, one thread: ours (plastic and
  //    linear law) and Bullet's on exactly the same candidate pairs.
  omp_set_num_threads(1);
  const CandidatePairs pairs = candidate_pairs(*model, pressed_end);
  fmt::print(
      "frozen configuration at t {:.4f} s: {} stem pairs, {} mesh pairs "
      "({:.2f} candidate pairs per segment), broadphase rebuild {:.1f} ms\n",
      pressed_end.time, pairs.stem_pairs.size(), pairs.link_pairs.size(),
      double(pairs.stem_pairs.size() + pairs.link_pairs.size()) / segments, 1e3 * pairs.seconds);
  const RebuildTiming rebuild = time_dbvt_rebuild(*model, pressed_start, pressed_end, pairs.skin);
  fmt::print(
      "  the same pair list kept by Bullet's btDbvtBroadphase ({} steps of motion, 1 thread): "
      "{:.1f} ms with its default (a tree query per setAabb), {:.1f} ms with "
      "m_deferedcollide = true; {} / {} overlapping pairs (sim/broadphase.cpp instead queries a "
      "btDbvt in parallel: the rebuild figure above)\n",
      two.steps + 2, 1e3 * rebuild.immediate_s, 1e3 * rebuild.deferred_s, rebuild.immediate_pairs,
      rebuild.deferred_pairs);
  const OwnNarrowphaseTiming plastic =
      time_own_narrowphase(*model, pressed_end, *model->contacts, pairs, opt.repeats);
  const auto linear_laws = linear_contact_matrix(scene.scenario, *model);
  const PairLaw& probe_law = linear_laws->law(0, 0);
  if (!probe_law.law || !std::holds_alternative<LinearLaw>(*probe_law.law)) {
    fmt::print(stderr, "internal: the linear contact matrix holds no linear law\n");
    return 1;
  }
  const OwnNarrowphaseTiming linear =
      time_own_narrowphase(*model, pressed_end, *linear_laws, pairs, opt.repeats);
  print_own("plastic", plastic);
  print_own("linear", linear);
  const auto law_ratio = [](const PairKindTiming& p, const PairKindTiming& l) {
    return l.total_ns_per_active() > 0.0 ? p.total_ns_per_active() / l.total_ns_per_active() : 0.0;
  };
  fmt::print(
      "  plastic / linear per active contact (quadrature + law): stem pairs {:.2f}x, "
      "mesh pairs {:.2f}x (goal <= 1.5x)\n",
      law_ratio(plastic.stem, linear.stem), law_ratio(plastic.mesh, linear.mesh));
  const BulletNarrowphaseTiming bullet =
      time_bullet_narrowphase(*model, pressed_end, pairs, opt.repeats);
  print_bullet("stem", bullet.stem, plastic.stem.total_ns);
  print_bullet("mesh", bullet.mesh, plastic.mesh.total_ns);
  // Bullet's narrowphase finds contact points only; our geometry part is the same job.
  fmt::print(
      "  geometry only (Bullet's dispatch finds points, no forces): bullet / ours = "
      "{:.2f} stem pairs, {:.2f} mesh pairs\n",
      bullet.stem.ns_per_pair() / plastic.stem.geometry_ns,
      bullet.mesh.ns_per_pair() / plastic.mesh.geometry_ns);
  const double bullet_all = bullet.all_ns_per_pair();
  fmt::print(
      "  all pairs: ours (geometry + law) {:.1f} ns/pair, bullet {:.1f} ns/pair: "
      "bullet / ours = {:.2f} (ours also computes the forces)\n",
      plastic.all_ns_per_pair(), bullet_all, bullet_all / plastic.all_ns_per_pair());
  fmt::print("  all pairs, geometry only: ours {:.1f} ns/pair: bullet / ours = {:.2f} (goal >= 5)\n",
             plastic.all_geometry_ns_per_pair(), bullet_all / plastic.all_geometry_ns_per_pair());
  // The machine's speed drifts between the two measurements above (seconds apart): repeat
  // both, one after the other, a few rounds, and report every round's ratio and the median.
  // The same for the plastic / linear ratio.
  {
    std::vector<double> bullet_ratios, stem_law_ratios, mesh_law_ratios;
    for (int round = 0; round < kRatioRounds; ++round) {
      const OwnNarrowphaseTiming own =
          time_own_narrowphase(*model, pressed_end, *model->contacts, pairs, opt.repeats);
      const OwnNarrowphaseTiming own_linear =
          time_own_narrowphase(*model, pressed_end, *linear_laws, pairs, opt.repeats);
      const BulletNarrowphaseTiming theirs =
          time_bullet_narrowphase(*model, pressed_end, pairs, opt.repeats);
      bullet_ratios.push_back(theirs.all_ns_per_pair() / own.all_geometry_ns_per_pair());
      stem_law_ratios.push_back(law_ratio(own.stem, own_linear.stem));
      mesh_law_ratios.push_back(law_ratio(own.mesh, own_linear.mesh));
    }
    auto rounds = [](std::vector<double> r) {
      std::string listed;
      for (const double x : r) listed += fmt::format("{}{:.2f}", listed.empty() ? "" : ", ", x);
      std::sort(r.begin(), r.end());
      return fmt::format("{} (median {:.2f})", listed, r[r.size() / 2]);
    };
    fmt::print("  {} rounds of ours (plastic, linear) then Bullet's, each a best of {}:\n",
               kRatioRounds, opt.repeats);
    fmt::print("    all pairs, geometry only: bullet / ours = {}; goal >= 5\n", rounds(bullet_ratios));
    fmt::print("    plastic / linear per active contact: stem pairs {}, mesh pairs {}; goal <= 1.5\n",
               rounds(stem_law_ratios), rounds(mesh_law_ratios));
  }
  const double in_sim =
      two.stage_seconds[static_cast<int>(Stage::Narrowphase)] * 1e9 /
      (double(two.steps) * double(pairs.stem_pairs.size() + pairs.link_pairs.size()));
  fmt::print(
      "  in the run (2 threads, narrowphase stage incl. gather / pairs at the end): "
      "{:.1f} ns/pair\n",
      in_sim);

  fmt::print("total {:.1f} s\n", seconds_since(start));
  for (const StageFigures* f : {&one, &two}) {
    fmt::print("segment-steps/s={:.0f} threads={} segments={}\n", f->segment_steps_per_second(),
               f->threads, f->segments);
  }
  return 0;
}
