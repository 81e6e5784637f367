#include "app/fit_validation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "app/energy_release_check.hpp"
#include "core/atomic_file.hpp"
#include "core/input_error.hpp"
#include "scenario/scenario_reader.hpp"
#include "model/machine_model.hpp"
#include "sim/model_builder.hpp"
#include "sim/simulation.hpp"

namespace stemsim {

namespace fs = std::filesystem;

namespace {

constexpr const char* kShippedScenario = "machines/plate-press/single-stem-plate.yaml";
constexpr double kMinRowTime = 1e-6;  // s between table rows where the gap does not change

std::string quoted(const fs::path& p) {
  std::string s = "\"";
  for (const char c : p.string())
    s += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return s + "\"";
}

std::string damping_yaml(const DampingSpec& d) {
  if (d.kind == DampingSpec::Kind::Restitution) return fmt::format("{{restitution: {}}}", d.value);
  if (d.kind == DampingSpec::Kind::Ratio) return fmt::format("{{ratio: {}}}", d.value);
  return "";
}

/// Table times (s): the measured path at the plate speed (fit_validation.hpp).
std::vector<double> table_times(const std::vector<double>& delta, double speed) {
  std::vector<double> t(delta.size(), 0.0);
  for (std::size_t i = 1; i < delta.size(); ++i)
    t[i] = t[i - 1] + std::max(std::abs(delta[i] - delta[i - 1]) / speed, kMinRowTime);
  return t;
}

/// D_sample - D_scenario (m): the plates touch the scenario's stem at position 0, so a thicker
/// sample touches the moving plate that much earlier (fit_validation.hpp).
double diameter_offset(const Scenario& base, const ValidationOptions& o) {
  const double scenario_d = base.stems.front().outer_diameter.nominal();
  return o.outer_diameter > 0.0 ? o.outer_diameter - scenario_d : 0.0;
}

/// A fitted d_touch the scenario's reader would refuse (d_touch < D of the stem).
void check_touch_below_diameter(const ContactFit& fit, const Scenario& base,
                                const ValidationOptions& o) {
  const double D =
      o.outer_diameter > 0.0 ? o.outer_diameter : base.stems.front().outer_diameter.nominal();
  double d_touch = fit.curve.d_touch;
  if (fit.damage.damaged_set) d_touch = std::max(d_touch, fit.damage.curve.d_touch);
  if (d_touch > D)
    throw InputError("command line", 0, "--validate",
                     fmt::format("a fitted d_touch <= the simulated stem's outer diameter D = {} m "
                                 "(give --diameter/--wall: without them d_touch is a "
                                 "placeholder, twice the largest deformation)",
                                 D),
                     fmt::format("{} m", d_touch));
}

/// The --set overrides of the header for `base`.
std::vector<std::string> validation_overrides(const Scenario& base, const ValidationOptions& o,
                                              const fs::path& stroke, double duration) {
  const double sample_length = o.sample_length;
  if (base.stems.size() != 1 || base.motion.empty())
    throw InputError(
        base.file, 0, base.motion.empty() ? "motion" : "stems",
        "a plate-press scenario with one stem group and a driven joint",
        fmt::format("{} stem groups, {} motions", base.stems.size(), base.motion.size()));
  const StemGroupSpec& g = base.stems.front();
  const Vec3 dir = g.placement.direction.normalized();
  // Centre kept along the stem; with another diameter the stem still lies on the fixed plate
  // (the press closes along z).
  const Vec3 start = g.placement.start + 0.5 * (g.length.nominal() - sample_length) * dir +
                     0.5 * diameter_offset(base, o) * Vec3::UnitZ();
  std::vector<std::string> s{
      fmt::format("stems.0.length={:.9g}", sample_length),
      "stems.0.count=1",
      "stems.0.segments=1",
      fmt::format("stems.0.placement.start=[{:.9g}, {:.9g}, {:.9g}]", start.x(), start.y(),
                  start.z()),
      "simulation.gravity=[0, 0, 0]",
      fmt::format("simulation.duration={:.9g}", duration),
      "output.vtk=false",
      fmt::format("motion.0.profile={{type: table, file: {}}}", quoted(fs::absolute(stroke)))};
  if (o.outer_diameter > 0.0) {
    s.push_back(fmt::format("stems.0.outer_diameter={:.9g}", o.outer_diameter));
    s.push_back(fmt::format("stems.0.wall_thickness={:.9g}", o.wall_thickness));
  }
  const auto material = base.materials.find(g.material);
  if (material == base.materials.end())
    throw InputError(base.file, 0, "stems.0.material", "a material of the scenario", g.material);
  for (const auto& [partner, contact] : material->second.contact) {
    const std::string key = fmt::format("materials.{}.contact.{}", g.material, partner);
    s.push_back(fmt::format("{}={{params: {}}}", key, quoted(fs::absolute(o.params))));
    const std::string damping = damping_yaml(contact.damping);
    if (!damping.empty()) s.push_back(fmt::format("{}.damping={}", key, damping));
  }
  return s;
}

/// World direction of the joint that drives the first motion, and the moving link it carries.
struct DrivenLink {
  std::size_t link = 0;  // index into MachineModel::moving_links
  int joint = -1;
};
DrivenLink driven_link(const Scenario& sc, const Model& m) {
  if (!m.machine) throw InputError(sc.file, 0, "machine", "a machine with a driven joint");
  const auto& joints = m.machine->description.joints;
  const std::string& name = sc.motion.front().joint;
  for (std::size_t k = 0; k < m.machine->moving_link_joint.size(); ++k) {
    const int j = m.machine->moving_link_joint[k];
    if (joints[std::size_t(j)].name == name) return {k, j};
  }
  throw InputError(sc.file, sc.line_of("motion.0.joint"), "motion.0.joint",
                   "a joint that carries a moving link", name);
}

Vec3 joint_axis_world(const Simulation& sim, int joint) {
  const MachineJoint& j = sim.model().machine->description.joints[std::size_t(joint)];
  const Eigen::Isometry3d world_T_joint =
      sim.link_poses()[std::size_t(j.parent_link)] * j.parent_T_joint;
  return (world_T_joint.linear() * j.axis).normalized();
}

}  // namespace

fs::path default_validation_scenario() {
  std::vector<fs::path> roots;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) roots.push_back(exe.parent_path());
  roots.push_back(fs::current_path());
  for (fs::path dir : roots)
    for (int up = 0; up < 8 && !dir.empty(); ++up, dir = dir.parent_path()) {
      if (fs::exists(dir / kShippedScenario)) return dir / kShippedScenario;
      if (dir == dir.parent_path()) break;
    }
  throw InputError("command line", 0, "--scenario",
                   fmt::format("a scenario for --validate (the shipped {} was not found above the "
                               "program or the current folder)",
                               kShippedScenario));
}

ValidationReport validate_fit(const ContactFit& fit, const ValidationOptions& o) {
  ValidationReport r;
  const std::vector<double> t = table_times(fit.displacement, o.plate_speed);
  fs::create_directories(o.work_dir);
  const fs::path stroke = o.work_dir / "stroke.csv";
  const Scenario base = read_scenario(o.scenario);
  if (base.stems.size() == 1) check_touch_below_diameter(fit, base, o);
  const double offset = base.stems.size() == 1 ? diameter_offset(base, o) : 0.0;  // m
  std::string table = "time (s),position (m)\n";
  for (std::size_t i = 0; i < t.size(); ++i)
    table += fmt::format("{:.9g},{:.9g}\n", t[i], offset - fit.displacement[i]);
  write_file_atomically(stroke, table);

  r.overrides = validation_overrides(base, o, stroke, t.back());
  const Scenario sc = read_scenario(o.scenario, r.overrides);
  BuiltScenario built = build_scenario(sc);
  Simulation sim(built.model, std::move(built.state));
  const DrivenLink driven = driven_link(sc, sim.model());
  r.time_step = sim.model().time_step;

  // Step to the end, sampling the axial force at each measured time (linear between steps).
  const auto wall_start = std::chrono::steady_clock::now();
  r.simulated_force.assign(t.size(), 0.0);
  double t_prev = sim.state().time, f_prev = 0.0;
  std::size_t next = 0;
  const double end = sim.model().duration;
  while (next < t.size()) {
    if (sim.state().time >= end - 0.5 * sim.state().time_step) {
      for (; next < t.size(); ++next) r.simulated_force[next] = f_prev;
      break;
    }
    sim.step();
    const double t_now = sim.state().time;
    const double f_now =
        sim.link_loads()[driven.link].force.dot(joint_axis_world(sim, driven.joint));
    for (; next < t.size() && t[next] <= t_now; ++next) {
      const double a = t_now > t_prev ? (t[next] - t_prev) / (t_now - t_prev) : 1.0;
      r.simulated_force[next] = f_prev + std::clamp(a, 0.0, 1.0) * (f_now - f_prev);
    }
    t_prev = t_now;
    f_prev = f_now;
  }
  r.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  r.steps = sim.state().step;
  r.simulated_time = sim.state().time;
  r.warnings = energy_release_warnings(sim.model(), sim.state());

  for (const double f : fit.force) r.peak_force = std::max(r.peak_force, std::abs(f));
  r.overall = fit_quality(fit.force, r.simulated_force);
  r.rms_relative = r.peak_force > 0.0 ? r.overall.rmse / r.peak_force : 0.0;
  r.passed = r.rms_relative <= o.tolerance;
  std::vector<std::size_t> virgin;
  for (const Branch& b : fit.branches)
    if (b.kind == BranchKind::Virgin)
      for (std::size_t i = b.begin; i < b.end; ++i) virgin.push_back(i);
  r.branches.push_back({BranchKind::Virgin, fit_quality(fit.force, r.simulated_force, virgin)});
  for (const Branch& b : fit.branches) {
    if (b.kind == BranchKind::Virgin) continue;
    std::vector<std::size_t> idx;
    for (std::size_t i = b.begin; i < b.end; ++i) idx.push_back(i);
    r.branches.push_back({b.kind, fit_quality(fit.force, r.simulated_force, idx)});
  }
  return r;
}

PlotSpec validation_plot(const ContactFit& fit, const ValidationReport& r,
                         const std::string& title) {
  PlotSpec p;
  p.title = title;
  p.x_label = "gap reduction (mm)";
  p.y_label = "force (N)";
  PlotSeries measured{"measured", {}, {}, PlotSeries::Style::Markers};
  PlotSeries simulated{"simulated (stemsim run, fitted law)", {}, {}, PlotSeries::Style::Line};
  PlotSeries replay{"fitted law (replayed history)", {}, {}, PlotSeries::Style::Line};
  for (std::size_t i = 0; i < fit.force.size(); ++i) {
    const double x = 1e3 * fit.displacement[i];
    measured.x.push_back(x);
    measured.y.push_back(fit.force[i]);
    simulated.x.push_back(x);
    simulated.y.push_back(r.simulated_force[i]);
    replay.x.push_back(x);
    replay.y.push_back(fit.predicted_force[i]);
  }
  p.series = {measured, simulated, replay};
  return p;
}

std::string validation_summary_text(const ValidationReport& r, double tolerance) {
  std::ostringstream s;
  s << fmt::format(
      "validation: RMS error {:.3g} % of the peak force {:.4g} N (tolerance {:.3g} %): {}; "
      "R^2 = {:.6f}\n",
      100.0 * r.rms_relative, r.peak_force, 100.0 * tolerance, r.passed ? "PASS" : "FAIL",
      r.overall.r2);
  for (std::size_t k = 0; k < r.branches.size(); ++k) {
    const BranchQuality& b = r.branches[k];
    s << fmt::format(
        "  branch {} {:<9}: R^2 = {:.6f}, RMS error {:.3g} % of the peak ({} points)\n", k + 1,
        branch_kind_name(b.kind), b.quality.r2,
        r.peak_force > 0.0 ? 100.0 * b.quality.rmse / r.peak_force : 0.0, b.quality.points);
  }
  s << fmt::format("  simulated {:.4g} s in {} steps of {:.3g} s, {:.3g} s wall\n",
                   r.simulated_time, r.steps, r.time_step, r.wall_seconds);
  for (const std::string& w : r.warnings) s << "  warning: " << w << "\n";
  return s.str();
}

}  // namespace stemsim
