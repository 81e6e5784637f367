// A scenario using every section reads into the structs with every value where it belongs.
#include "full_scenario.hpp"

namespace stemsim::test {
namespace {

using ::testing::ElementsAre;

class FullScenario : public ::testing::Test {
 protected:
  void SetUp() override { s = read_scenario(write_full_scenario(dir)); }
  TempDir dir;
  Scenario s;
};

TEST_F(FullScenario, TopLevelAndPathsAreAbsolute) {
  EXPECT_EQ(s.name, "full-scenario");
  EXPECT_EQ(s.file, (dir.path() / "scenario.yaml").string());
  EXPECT_EQ(s.machine_file, (dir.path() / "machine/press.urdf").string());
  EXPECT_EQ(s.packages.at("press"), (dir.path() / "machine").string());
  EXPECT_EQ(s.link_materials.at("top_plate"), "steel");
  EXPECT_EQ(s.link_materials.at("belt"), "rubber");
}

TEST_F(FullScenario, MotionProfiles) {
  ASSERT_EQ(s.motion.size(), 5u);
  const auto& ramp = s.motion[0];
  EXPECT_EQ(ramp.joint, "top_plate_slide");
  EXPECT_EQ(ramp.profile.type, MotionProfileSpec::Type::Ramp);
  EXPECT_DOUBLE_EQ(ramp.profile.velocity, -0.005);
  EXPECT_DOUBLE_EQ(ramp.profile.start_time, 0.01);
  EXPECT_EQ(ramp.source.line, line_of(kFullScenario, "- joint: top_plate_slide"));

  const auto& cycles = s.motion[1].profile;
  EXPECT_EQ(cycles.type, MotionProfileSpec::Type::Cycles);
  EXPECT_THAT(cycles.amplitudes, ElementsAre(0.001, 0.002));

  const auto& table = s.motion[2].profile;
  EXPECT_EQ(table.type, MotionProfileSpec::Type::Table);
  EXPECT_EQ(table.table_file, (dir.path() / "stroke.csv").string());
  EXPECT_THAT(table.table_time, ElementsAre(0.0, 0.1, 0.2));
  EXPECT_THAT(table.table_position, ElementsAre(0.0, 0.002, 0.001));

  const auto& crank = s.motion[3].profile;
  EXPECT_EQ(crank.type, MotionProfileSpec::Type::Crank);
  EXPECT_DOUBLE_EQ(crank.radius, 0.35);
  EXPECT_DOUBLE_EQ(crank.rod, 1.2);
  EXPECT_DOUBLE_EQ(crank.rpm, 90);
  EXPECT_DOUBLE_EQ(crank.phase, 0.5);
  EXPECT_EQ(s.motion[4].profile.type, MotionProfileSpec::Type::Hold);
}

TEST_F(FullScenario, MaterialProperties) {
  ASSERT_EQ(s.materials.size(), 2u);
  const MaterialSpec& w = s.materials.at("wheat");
  EXPECT_EQ(w.name, "wheat");
  EXPECT_DOUBLE_EQ(w.wall_density, 1500);
  EXPECT_DOUBLE_EQ(w.youngs_modulus, 5.0e9);
  EXPECT_DOUBLE_EQ(w.shear_modulus, 4.0e8);
  EXPECT_DOUBLE_EQ(w.yield_stress, 2.0e7);
  EXPECT_DOUBLE_EQ(w.hoop_modulus, 3.0e9);
  EXPECT_DOUBLE_EQ(w.joint_damping_ratio, 0.1);
  EXPECT_DOUBLE_EQ(w.critical_moment, 0.02);
  EXPECT_DOUBLE_EQ(w.buckled_bending_factor, 0.05);
  EXPECT_DOUBLE_EQ(w.friction.at("steel").mu, 0.27);
  EXPECT_DOUBLE_EQ(w.friction.at("steel").gamma_t, 0.0);
  EXPECT_DOUBLE_EQ(w.friction.at("wheat").mu, 0.23);
  EXPECT_DOUBLE_EQ(w.friction.at("wheat").gamma_t, 5.0);
  // Defaults where the file says nothing.
  const MaterialSpec& b = s.materials.at("barley");
  EXPECT_DOUBLE_EQ(b.shear_modulus, 0.0);
  EXPECT_DOUBLE_EQ(b.buckled_bending_factor, 0.05);
}

TEST_F(FullScenario, ContactFromParamsFile) {
  const ContactSpec& c = s.materials.at("wheat").contact.at("steel");
  const std::string params = (dir.path() / "params/wheat-steel.yaml").string();
  EXPECT_EQ(c.model, "plastic");
  EXPECT_EQ(c.source.file, params);
  ASSERT_EQ(c.intact.loading.form, LoadingSpec::Form::Curve);
  EXPECT_EQ(c.intact.loading.source.file, params);
  EXPECT_EQ(c.intact.loading.source.key, "materials.wheat.contact.steel.loading.curve");
  EXPECT_EQ(c.intact.loading.source.line, line_of(kWheatSteelParams, "curve: {k_e: 9.0e6"));
  EXPECT_DOUBLE_EQ(c.intact.loading.curve.k_e, 9.0e6);
  EXPECT_DOUBLE_EQ(c.intact.loading.curve.f_y, 600);
  EXPECT_DOUBLE_EQ(c.intact.loading.curve.k_p, 2.0e4);
  EXPECT_DOUBLE_EQ(c.intact.loading.curve.d_touch, 1.25e-3);
  EXPECT_DOUBLE_EQ(c.intact.loading.curve.k_d, 5.0e9);
  EXPECT_DOUBLE_EQ(c.intact.plasticity.elastic_limit, 6.0e-5);
  EXPECT_DOUBLE_EQ(c.intact.plasticity.lambda_p, 0.6);
  EXPECT_DOUBLE_EQ(c.intact.plasticity.unload_exponent, 2.0);
  EXPECT_TRUE(c.has_damage);
  EXPECT_DOUBLE_EQ(c.crack_deformation, 8.0e-4);
  EXPECT_DOUBLE_EQ(c.bending_factor, 0.1);
  ASSERT_TRUE(c.damaged.has_value());
  EXPECT_DOUBLE_EQ(c.damaged->loading.curve.k_e, 3.0e6);
  EXPECT_DOUBLE_EQ(c.damaged->loading.curve.f_y, 200);
  // The damaged set names no plasticity: it keeps the intact one.
  EXPECT_DOUBLE_EQ(c.damaged->plasticity.lambda_p, 0.6);
  EXPECT_EQ(c.damping.kind, DampingSpec::Kind::Restitution);
  EXPECT_DOUBLE_EQ(c.damping.value, 0.5);
}

TEST_F(FullScenario, InlineContactBlocks) {
  const ContactSpec& ww = s.materials.at("wheat").contact.at("wheat");
  ASSERT_EQ(ww.intact.loading.form, LoadingSpec::Form::Table);
  EXPECT_THAT(ww.intact.loading.deformation, ElementsAre(0, 1.0e-4, 3.0e-4));
  EXPECT_THAT(ww.intact.loading.force_per_length, ElementsAre(0, 900, 1500));
  EXPECT_THAT(ww.intact.plasticity.table_d_max, ElementsAre(0, 1.0e-4, 5.0e-4));
  EXPECT_THAT(ww.intact.plasticity.table_d_p, ElementsAre(0, 4.0e-5, 3.0e-4));
  EXPECT_DOUBLE_EQ(ww.intact.plasticity.unload_exponent, 1.5);
  EXPECT_FALSE(ww.has_damage);
  EXPECT_EQ(ww.damping.kind, DampingSpec::Kind::Ratio);
  EXPECT_DOUBLE_EQ(ww.damping.value, 0.2);
  EXPECT_EQ(ww.source.file, (dir.path() / "scenario.yaml").string());

  const ContactSpec& rubber = s.materials.at("wheat").contact.at("rubber");
  EXPECT_EQ(rubber.model, "hertz");
  EXPECT_DOUBLE_EQ(rubber.k, 1.0e6);
  EXPECT_DOUBLE_EQ(rubber.damping.value, 0.8);

  const ContactSpec& linear = s.materials.at("barley").contact.at("steel");
  EXPECT_EQ(linear.model, "linear");
  EXPECT_DOUBLE_EQ(linear.k, 2.0e4);
  EXPECT_EQ(linear.damping.kind, DampingSpec::Kind::None);

  const LoadingSpec& plate = s.materials.at("barley").contact.at("wheat").intact.loading;
  ASSERT_EQ(plate.form, LoadingSpec::Form::PlateTest);
  EXPECT_THAT(plate.gap_reduction, ElementsAre(0, 2.0e-4, 6.0e-4));
  EXPECT_THAT(plate.force, ElementsAre(0, 3, 5));
  EXPECT_DOUBLE_EQ(plate.sample_length, 0.01);
}

TEST_F(FullScenario, StemGroupWithDistributions) {
  ASSERT_EQ(s.stems.size(), 2u);
  const StemGroupSpec& g = s.stems[0];
  EXPECT_EQ(g.material, "wheat");
  EXPECT_EQ(g.count, 3);
  EXPECT_EQ(g.segments, 12);
  EXPECT_EQ(g.length.kind, Distribution::Kind::Normal);
  EXPECT_TRUE(g.length.truncated);
  EXPECT_DOUBLE_EQ(g.length.mean, 0.05);
  EXPECT_DOUBLE_EQ(g.length.sd, 0.005);
  EXPECT_DOUBLE_EQ(g.length.lowest(), 0.04);
  EXPECT_DOUBLE_EQ(g.length.highest(), 0.06);
  EXPECT_EQ(g.length.source.key, "stems.0.length");
  EXPECT_EQ(g.outer_diameter.kind, Distribution::Kind::Lognormal);
  EXPECT_FALSE(g.outer_diameter.truncated);  // a lognormal is positive anyway
  EXPECT_DOUBLE_EQ(g.outer_diameter.nominal(), 0.0035);
  EXPECT_EQ(g.wall_thickness.kind, Distribution::Kind::Uniform);
  EXPECT_DOUBLE_EQ(g.wall_thickness.nominal(), 0.0005);
  EXPECT_EQ(g.curvature.kind, Distribution::Kind::Empirical);
  EXPECT_DOUBLE_EQ(g.curvature.nominal(), 2.0);  // (0*1 + 2*2 + 4*1) / 4
  EXPECT_TRUE(g.curvature_direction.isApprox(Vec3::UnitZ()));
  EXPECT_DOUBLE_EQ(g.taper.value, 0.9);
  EXPECT_TRUE(g.damaged);
  EXPECT_EQ(g.placement.type, PlacementSpec::Type::Line);
  EXPECT_TRUE(g.placement.start.isApprox(Vec3(0, 0, 0.00175)));
  EXPECT_TRUE(g.placement.direction.isApprox(Vec3::UnitX()));  // normalised
  EXPECT_DOUBLE_EQ(g.placement.spacing, 0.01);
  ASSERT_EQ(g.supports.size(), 2u);
  EXPECT_DOUBLE_EQ(g.supports[0].at, 0.0);
  EXPECT_EQ(g.supports[0].type, SupportSpec::Type::Clamped);
  EXPECT_DOUBLE_EQ(g.supports[1].at, 0.5);
  EXPECT_EQ(g.supports[1].type, SupportSpec::Type::Pinned);
  ASSERT_EQ(g.loads.size(), 1u);
  EXPECT_DOUBLE_EQ(g.loads[0].at, 1.0);
  EXPECT_TRUE(g.loads[0].force.isApprox(Vec3(0, 0, -0.01)));
  EXPECT_TRUE(g.initial_velocity.isApprox(Vec3(0.1, 0, 0)));
  EXPECT_TRUE(g.initial_angular_velocity.isApprox(Vec3(0, 0, 1)));

  const StemGroupSpec& fill = s.stems[1];
  EXPECT_EQ(fill.segments, 10);  // default
  EXPECT_EQ(fill.placement.type, PlacementSpec::Type::Fill);
  EXPECT_FALSE(fill.placement.random_orientation);
  EXPECT_TRUE(fill.placement.region.hi.isApprox(Vec3(0.2, 0.2, 0.1)));
  EXPECT_TRUE(fill.placement.direction.isApprox(Vec3::UnitY()));
  EXPECT_EQ(fill.length.kind, Distribution::Kind::Constant);
  EXPECT_DOUBLE_EQ(fill.length.value, 0.1);
}

TEST_F(FullScenario, RunSettingsAndExpectations) {
  EXPECT_DOUBLE_EQ(s.simulation.duration, 0.4);
  EXPECT_FALSE(s.simulation.auto_time_step);
  EXPECT_DOUBLE_EQ(s.simulation.time_step, 1.0e-6);
  EXPECT_DOUBLE_EQ(s.simulation.safety_factor, 0.5);
  EXPECT_DOUBLE_EQ(s.simulation.mass_scaling, 100);
  EXPECT_TRUE(s.simulation.gravity.isApprox(Vec3(0, 0, -9.81)));
  EXPECT_DOUBLE_EQ(s.simulation.global_damping, 2);
  EXPECT_EQ(s.simulation.seed, 42u);
  EXPECT_EQ(s.simulation.history_stations, 8);
  EXPECT_DOUBLE_EQ(s.output.every, 0.001);
  EXPECT_FALSE(s.output.vtk);
  EXPECT_TRUE(s.output.plots);
  ASSERT_EQ(s.expect.size(), 2u);
  EXPECT_EQ(s.expect[0].metric, "peak_force.top_plate");
  EXPECT_DOUBLE_EQ(s.expect[0].value, 12.3);
  EXPECT_DOUBLE_EQ(s.expect[0].rel_tol, 0.05);
  EXPECT_DOUBLE_EQ(s.expect[1].abs_tol, 0.01);
  EXPECT_EQ(s.expect[1].source.line, line_of(kFullScenario, "metric: damaged_fraction"));
}

/// The smallest scenario file: one material, one stem, the given `simulation:` line.
std::string minimal_scenario(const std::string& simulation) {
  return R"(name: minimal
materials:
  wheat: {wall_density: 1500, youngs_modulus: 5.0e9}
stems:
  - {material: wheat, length: 0.05, outer_diameter: 0.0035, wall_thickness: 0.0005}
)" + simulation + "\n";
}

TEST(MinimalScenario, DefaultsAndAutoTimeStep) {
  TempDir dir;
  const auto file = dir.write("min.yaml", minimal_scenario("simulation: {duration: 0.1, time_step: auto}"));
  const Scenario s = read_scenario(file);
  EXPECT_TRUE(s.machine_file.empty());
  EXPECT_TRUE(s.simulation.auto_time_step);
  EXPECT_EQ(s.stems[0].count, 1);
  EXPECT_EQ(s.stems[0].placement.type, PlacementSpec::Type::Line);
  EXPECT_TRUE(s.output.vtk);
  EXPECT_EQ(s.simulation.history_stations, 0);  // automatic: from the stem radius (model builder)
  EXPECT_FALSE(s.simulation.adaptive_time_step);   // asked for by name
}

TEST(MinimalScenario, ATimeStepLeftOutIsAdaptive) {
  TempDir dir;
  const auto file = dir.write("min.yaml", minimal_scenario("simulation: {duration: 0.1}"));
  const Scenario s = read_scenario(file);
  EXPECT_TRUE(s.simulation.adaptive_time_step);
  EXPECT_DOUBLE_EQ(s.simulation.safety_factor, 0.3);
}

}  // namespace
}  // namespace stemsim::test
