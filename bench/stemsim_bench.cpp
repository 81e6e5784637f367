// stemsim_bench: see bench/README.md.
#include <chrono>
#include <cstdlib>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <omp.h>

#include "bench_scene.hpp"
#include "sim/simulation.hpp"
#include "stage_figures.hpp"

using namespace stemsim;
using namespace stemsim::bench;

int main(int argc, char** argv) {
  const std::string yaml = STEMSIM_BENCH_YAML;
  const int stems = argc > 1 ? std::atoi(argv[1]) : 0;
  const long settle = argc > 2 ? std::atol(argv[2]) : 1000;
  auto t0 = std::chrono::steady_clock::now();
  BenchScene scene = load_bench_scene(yaml, LawChoice::Plastic, stems);
  auto t1 = std::chrono::steady_clock::now();
  const Model& m = *scene.built.model;
  fmt::print("built {} segments in {:.2f} s, dt {:.3g} s (limit {:.3g})\n", m.segments.size(),
             std::chrono::duration<double>(t1 - t0).count(), m.time_step, m.time_step_limit);
  fmt::print("mass {:.3g} inertia {} {} {} hl {:.3g} Ek0 {:.3g}\n", m.segments.mass[0], m.segments.inertia_body[0].x(), m.segments.inertia_body[0].y(), m.segments.inertia_body[0].z(), m.segments.half_length[0], scene.built.state.energy.kinetic);
  omp_set_num_threads(2);
  Simulation sim(scene.built.model, scene.built.state);
  for (long i = 0; i < settle; ++i) {
    sim.step();
    if (i % 100 == 99) {
      const State& s = sim.state();
      double zmax = -1, zmean = 0;
      for (const auto& p : s.position) { zmax = std::max(zmax, p.z()); zmean += p.z(); }
      zmean /= s.position.size();
      double vmax = 0, wmax = 0;
      for (const auto& v : s.velocity) vmax = std::max(vmax, v.norm());
      for (const auto& w : s.angular_velocity) wmax = std::max(wmax, w.norm());
      fmt::print("vmax {:.3g} wmax {:.3g} q [{}]\n", vmax, wmax, fmt::join(s.machine_position, " "));
      fmt::print("step {} t {:.4f} plate {:.4f} zmax {:.4f} zmean {:.4f} Ek {:.3g} load {:.3g}\n",
                 i + 1, s.time, s.machine_position.empty() ? 0.0 : s.machine_position.back(), zmax,
                 zmean, s.energy.kinetic,
                 sim.link_loads().empty() ? 0.0 : sim.link_loads()[0].force.z());
    }
  }
  StageFigures f = time_steps(scene.built.model, sim.state(), 1, 2, 20, nullptr);
  print_stage_table(f);
  f = time_steps(scene.built.model, sim.state(), 2, 2, 20, nullptr);
  print_stage_table(f);
  return 0;
}
