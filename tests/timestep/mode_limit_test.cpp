// The bounds the adaptive step takes for the joints and for a free end that may begin to bear
// (src/sim/stable_time_step.hpp) hold the fastest mode of the state, measured here: K = -dF/dx
// by central differences of the forces (three translations and three rotations of every
// segment), M the segments' masses and world inertia tensors, omega_max^2 the largest
// eigenvalue of K x = lambda M x (Eigen's generalized symmetric solver, K symmetrised).
// - A free straight straw of 10 segments: its fastest joint mode is the axial one (the
//   segments' ends held together across the axis at a quarter of the axial stiffness,
//   stems/stem_builder.hpp); with one isotropic point spring the zig-zag mode, where the
//   segments also turn, was twice as fast (1.02e12 against 5.2e11 1/s^2, measured here with
//   kJointShearFraction = 1). The bound is above omega_max^2 and within 50 % of it.
// - A one-segment straw standing on the plate at c = 0.55 ... 1 (the cosine between its axis
//   and the plate normal) with its end cap 20 um into the steel: the end-contact law bears,
//   and its omega_max^2 stays below what the adaptive step allows for a contact beginning.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>

#include "contact_stage/contact_stage.hpp"
#include "repo_paths.hpp"
#include "sim/joint_forces.hpp"
#include "sim/model_builder.hpp"
#include "sim/stable_time_step.hpp"
#include "step_fixture.hpp"
#include "temp_dir.hpp"
#include "wheat_material.hpp"

namespace stemsim::test {
namespace {

/// All generalized forces (f, tau of every segment) of `state` at rest: joints, and the
/// contacts of a fresh stage when the model has any.
Eigen::VectorXd forces(const Model& model, State state) {
  state = at_rest(std::move(state));
  if (auto stage = make_contact_stage(model)) {
    StageTimer timer;
    stage->compute(model, state, timer, 0.0);
  }
  std::vector<JointResult> joints;
  apply_joint_forces(model, state, joints);
  const auto n = static_cast<Eigen::Index>(model.segments.size());
  Eigen::VectorXd g(6 * n);
  for (Eigen::Index s = 0; s < n; ++s) {
    g.segment<3>(6 * s) = state.force[s];
    g.segment<3>(6 * s + 3) = state.torque[s];
  }
  return g;
}

struct Modes {
  double fastest = 0.0;  // 1/s^2, largest eigenvalue of M^-1 K
  double axial = 0.0;    // 1/s^2, the same over the x translations alone
};

Modes measure(const Model& model, const State& state) {
  const auto n = static_cast<Eigen::Index>(model.segments.size());
  Eigen::MatrixXd K(6 * n, 6 * n), M = Eigen::MatrixXd::Zero(6 * n, 6 * n);
  const double h = 1e-9, phi = 1e-7;  // m, rad
  for (Eigen::Index s = 0; s < n; ++s) {
    const Mat3 R = state.orientation[s].toRotationMatrix();
    M.block<3, 3>(6 * s, 6 * s) = model.segments.mass[s] * Mat3::Identity();
    M.block<3, 3>(6 * s + 3, 6 * s + 3) = R * model.segments.inertia_body[s].asDiagonal() * R.transpose();
    for (int axis = 0; axis < 6; ++axis) {
      auto moved = [&](double amount) {
        State x = state;
        if (axis < 3) {
          x.position[s][axis] += amount;
        } else {
          x.orientation[s] =
              (Eigen::AngleAxisd(amount, Vec3::Unit(axis - 3)) * x.orientation[s]).normalized();
        }
        return forces(model, x);
      };
      const double step = axis < 3 ? h : phi;
      K.col(6 * s + axis) = -(moved(step) - moved(-step)) / (2.0 * step);
    }
  }
  const Eigen::MatrixXd Ks = 0.5 * (K + K.transpose());
  Modes m;
  m.fastest = Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd>(Ks, M, Eigen::EigenvaluesOnly)
                  .eigenvalues()
                  .maxCoeff();
  Eigen::MatrixXd Kx(n, n), Mx = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    Mx(i, i) = model.segments.mass[i];
    for (Eigen::Index j = 0; j < n; ++j) Kx(i, j) = Ks(6 * i, 6 * j);
  }
  m.axial = Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd>(Kx, Mx, Eigen::EigenvaluesOnly)
                .eigenvalues()
                .maxCoeff();
  return m;
}

TEST(ModeLimit, AFreeStrawsFastestJointModeIsItsAxialOneAndTheBoundHoldsIt) {
  TempDir dir("mode-limit");
  dir.write("straw.yaml", R"(name: free-straw
materials:
  wheat: {wall_density: 1500, youngs_modulus: 5.0e9, shear_modulus: 4.0e8, joint_damping: 0.05}
stems:
  - material: wheat
    count: 1
    length: 0.05
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 10
    placement: {type: line, start: [0, 0, 0.01], direction: [1, 0, 0]}
simulation: {duration: 0.01, time_step: adaptive}
output: {vtk: false}
)");
  const BuiltScenario built = build_scenario(read_scenario(dir / "straw.yaml", {}));
  const Modes m = measure(*built.model, built.state);
  const std::vector<double> bound = joint_lambda(*built.model);
  const double largest = *std::max_element(bound.begin(), bound.end());
  std::printf("free straw: omega_max^2 %.4g, axial %.4g, bound %.4g 1/s^2\n", m.fastest, m.axial, largest);
  EXPECT_LE(m.fastest, 1.05 * m.axial);  // no mode faster than the axial one
  EXPECT_GE(largest, m.fastest);
  EXPECT_LE(largest, 1.5 * m.fastest);
}

TEST(ModeLimit, AStrawEndBearingOnThePlateStaysWithinTheBoundForAContactBeginning) {
  TempDir dir("mode-limit-end");
  dir.write("hold.csv", "time,position\n0,0.02\n1,0.02\n");
  const double R = 0.00175, overlap = 20e-6, length = 0.01;  // m
  double tightest = 0.0;  // measured / allowed
  for (const double c : {0.55, 0.7, 0.8, 0.866, 0.95, 1.0}) {
    SCOPED_TRACE(c);
    // The straw's lower end (s = 0, outward -d) points into the plate at cos c: d_z = c.
    const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
    const std::string yaml =
        "name: end-on\nmachine: " + source_path("machines/plate-press").string() +
        "/plate-press.urdf\nmotion:\n  - joint: top_plate_slide\n    profile: {type: table, file: hold.csv}\n" +
        wheat_materials_yaml() + "stems:\n  - material: wheat\n    count: 1\n    length: " +
        std::to_string(length) +
        "\n    outer_diameter: 0.0035\n    wall_thickness: 0.0005\n    segments: 1\n"
        "    placement: {type: line, start: [0, 0, " + std::to_string(R - overlap) + "], direction: [" +
        std::to_string(s) + ", 0, " + std::to_string(c) + "]}\n"
        "simulation: {duration: 0.01, time_step: adaptive}\noutput: {vtk: false}\n";
    dir.write("end.yaml", yaml);
    const BuiltScenario built = build_scenario(read_scenario(dir / "end.yaml", {}));
    const Modes m = measure(*built.model, built.state);
    const double allowed = built.model->step_bounds.joint_lambda[0] + built.model->step_bounds.touch_lambda[0];
    std::printf("end on the plate at c = %.3g: omega_max^2 %.4g, allowed for a contact beginning %.4g 1/s^2\n",
                c, m.fastest, allowed);
    EXPECT_LE(m.fastest, allowed);
    tightest = std::max(tightest, m.fastest / allowed);
  }
  EXPECT_GT(tightest, 0.8);  // at its worst angle the bound is what the end contact reaches
}

}  // namespace
}  // namespace stemsim::test
