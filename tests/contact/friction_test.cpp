// Werner–Haff friction: viscous below the Coulomb cap, capped at mu |F_n|, opposing v_t.
#include "contact/friction.hpp"

#include <gtest/gtest.h>

namespace stemsim {
namespace {

TEST(WernerHaff, ViscousBelowTheCap) {
  const Vec3 v(0.001, -0.002, 0.0);
  const FrictionForce f = werner_haff_friction(v, 10.0, 0.3, 50.0);  // 50 * 2.24e-3 < 3 N
  EXPECT_FALSE(f.sliding);
  EXPECT_NEAR((f.force + 50.0 * v).norm(), 0.0, 1e-15);
  EXPECT_NEAR(f.dissipated_power, 50.0 * v.squaredNorm(), 1e-15);
}

TEST(WernerHaff, CapsAtMuFnOppositeToTheSlip) {
  const Vec3 v(0.3, 0.4, 0.0);  // |v| = 0.5 m/s
  for (double fn : {10.0, -10.0}) {
    const FrictionForce f = werner_haff_friction(v, fn, 0.3, 1e4);
    EXPECT_TRUE(f.sliding);
    EXPECT_NEAR(f.force.norm(), 3.0, 1e-12);
    EXPECT_NEAR(f.force.normalized().dot(v.normalized()), -1.0, 1e-12);
    EXPECT_NEAR(f.dissipated_power, 3.0 * 0.5, 1e-12);
  }
}

TEST(WernerHaff, NoSlipNoForce) {
  const FrictionForce f = werner_haff_friction(Vec3::Zero(), 10.0, 0.3, 1e4);
  EXPECT_EQ(f.force, Vec3::Zero());
  EXPECT_EQ(f.dissipated_power, 0.0);
}

TEST(WernerHaff, TangentialVelocityDropsTheNormalPart) {
  const Vec3 n = Vec3(1, 1, 0).normalized();
  const Vec3 vt = tangential_velocity(Vec3(1, 2, 3), n);
  EXPECT_NEAR(vt.dot(n), 0.0, 1e-15);
  EXPECT_NEAR(vt.z(), 3.0, 1e-15);
}

}  // namespace
}  // namespace stemsim
