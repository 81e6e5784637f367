#pragma once
// Scenarios built in code for the analytic stem tests: a wheat straw (D 3.5 mm, t 0.5 mm,
// E 5 GPa, physics.md §1) with n segments along x.
#include <cmath>
#include <string>

#include "scenario/scenario.hpp"
#include "stems/tube_section.hpp"

namespace stemsim::test {

constexpr double kDiameter = 3.5e-3;    // m
constexpr double kWall = 0.5e-3;        // m
constexpr double kYoungs = 5.0e9;       // Pa
constexpr double kShear = 4.0e8;        // Pa
constexpr double kWallDensity = 1500;   // kg/m^3

inline TubeSection wheat_section() { return TubeSection{0.5 * kDiameter, kWall}; }
inline double wheat_EI() { return kYoungs * wheat_section().second_moment(); }  // N m^2
inline double wheat_EA() { return kYoungs * wheat_section().area(); }           // N

inline MaterialSpec wheat_material() {
  MaterialSpec m;
  m.name = "wheat";
  m.wall_density = kWallDensity;
  m.youngs_modulus = kYoungs;
  m.shear_modulus = kShear;
  return m;
}

/// One straight stem of `length` along +x starting at the origin.
inline Scenario single_stem(double length, int segments, double duration) {
  Scenario sc;
  sc.name = "test-stem";
  sc.file = "test.yaml";
  sc.materials["wheat"] = wheat_material();
  StemGroupSpec g;
  g.material = "wheat";
  g.count = 1;
  g.segments = segments;
  g.length = Distribution::constant(length);
  g.outer_diameter = Distribution::constant(kDiameter);
  g.wall_thickness = Distribution::constant(kWall);
  g.placement.type = PlacementSpec::Type::Line;
  g.placement.start = Vec3::Zero();
  g.placement.direction = Vec3::UnitX();
  sc.stems.push_back(g);
  sc.simulation.duration = duration;
  sc.simulation.auto_time_step = true;
  sc.output.vtk = false;
  return sc;
}

/// `stems` randomly oriented wheat stems of `length` and `segments` placed without overlap
/// (the `fill` placement) in the cube [0, side]^3 (m).
inline Scenario random_fill(const char* name, int stems, int segments, double length, double side) {
  Scenario sc;
  sc.name = name;
  sc.file = std::string(name) + ".yaml";
  sc.materials["wheat"] = wheat_material();
  StemGroupSpec g;
  g.material = "wheat";
  g.count = stems;
  g.segments = segments;
  g.length = Distribution::constant(length);
  g.outer_diameter = Distribution::constant(kDiameter);
  g.wall_thickness = Distribution::constant(kWall);
  g.placement.type = PlacementSpec::Type::Fill;
  g.placement.region.lo = Vec3::Zero();
  g.placement.region.hi = Vec3::Constant(side);
  g.placement.random_orientation = true;
  sc.stems.push_back(g);
  sc.simulation.duration = 0.01;
  sc.output.vtk = false;
  return sc;
}

}  // namespace stemsim::test
