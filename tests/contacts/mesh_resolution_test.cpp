// Issue 3 / physics.md §2: a capsule lying on a plate gets the same force whether the plate is
// 2 triangles or 2000 (edges and vertices under it), with the linear point law (seed Eq. 1)
// and the line-integrated plastic law.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "plate_rig.hpp"

namespace stemsim::test {
namespace {

constexpr double kRadius = 0.5 * kStemDiameter;  // m
constexpr double kOverlap = 1.0e-4;              // m, at the segment centre

struct Pose {
  const char* name;
  Vec3 centre;     // m
  Vec3 direction;  // unit
};

Vec3 flat(double yaw) { return Vec3(std::cos(yaw), std::sin(yaw), 0.0); }
Vec3 tilted(double yaw, double slope) {
  return Vec3(std::cos(yaw), std::sin(yaw), slope).normalized();
}

// Poses on the plate (centre overlap kOverlap); the 2-triangle plate's diagonal is y = x.
const Pose kPoses[] = {
    {"flat across the 2-triangle diagonal", Vec3(0.0, 0.0, kRadius - kOverlap), flat(0.0)},
    {"flat along grid lines", Vec3(0.0125, -0.008, kRadius - kOverlap), flat(0.0)},
    {"flat at 37 degrees", Vec3(-0.0213, 0.0171, kRadius - kOverlap), flat(0.6458)},
    {"flat along y", Vec3(0.0301, 0.02, kRadius - kOverlap), flat(0.5 * M_PI)},
    {"tilted, fully in contact", Vec3(0.011, 0.007, kRadius - kOverlap), tilted(0.3, 0.01)},
    {"tilted, partly in contact", Vec3(-0.017, -0.019, kRadius - kOverlap), tilted(2.1, 0.03)},
};

/// Line-law force: integral of kPlasticKe * max(0, R - z(s)) ds along the axis (m of length).
double analytic_plastic_force(const Pose& p) {
  const double dz = p.direction.z() * kStemLength;  // m, rise over the segment
  const double d0 = kRadius - (p.centre.z() - 0.5 * dz), d1 = kRadius - (p.centre.z() + 0.5 * dz);
  if (d0 > 0.0 && d1 > 0.0) return kPlasticKe * 0.5 * (d0 + d1) * kStemLength;
  const double deep = std::max(d0, d1), shallow = std::min(d0, d1);
  const double contact_length = kStemLength * deep / (deep - shallow);
  return kPlasticKe * 0.5 * deep * contact_length;
}

/// Point-law force: k times the deepest overlap.
double analytic_linear_force(const Pose& p) {
  const double half_rise = 0.5 * std::abs(p.direction.z()) * kStemLength;
  return kLinearK * (kRadius - p.centre.z() + half_rise);
}

void expect_same_on_coarse_and_fine(const std::string& law, double (*analytic)(const Pose&)) {
  for (const Pose& p : kPoses) {
    SCOPED_TRACE(p.name);
    const PlateContact coarse = plate_contact(law, 1, 1, p.centre, p.direction);  // 2
    const PlateContact fine = plate_contact(law, 40, 25, p.centre, p.direction);  // 2000
    const double f_coarse = -coarse.on_plate.z(), f_fine = -fine.on_plate.z();
    const double expected = analytic(p);
    std::cout << "  [" << p.name << "] F(2 triangles) = " << f_coarse
              << " N, F(2000 triangles) = " << f_fine
              << " N, ratio - 1 = " << f_fine / f_coarse - 1.0 << ", analytic " << expected
              << " N\n";
    ASSERT_GT(f_coarse, 0.0);
    EXPECT_NEAR(f_fine / f_coarse, 1.0, 0.005);
    EXPECT_NEAR(f_coarse, expected, 1e-9 * expected);
    EXPECT_NEAR(f_fine, expected, 1e-9 * expected);
    // The plate is flat: the force is normal to it (to the float precision of mesh vertices
    // read through assimp), and the stem feels the opposite.
    EXPECT_NEAR(fine.on_plate.head<2>().norm(), 0.0, 1e-6 * expected);
    EXPECT_NEAR((fine.on_plate + fine.on_stem).norm(), 0.0, 1e-12 * expected);
  }
}

TEST(MeshResolution, LinearLawForceIsTheSameOn2And2000Triangles) {
  expect_same_on_coarse_and_fine(kLinearLaw, analytic_linear_force);
}

TEST(MeshResolution, PlasticLawForceIsTheSameOn2And2000Triangles) {
  expect_same_on_coarse_and_fine(kPlasticLaw, analytic_plastic_force);
}

}  // namespace
}  // namespace stemsim::test
