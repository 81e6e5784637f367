#pragma once
// A flat plate (OBJ grid in the plane z = 0, normal +z) on a held prismatic joint, so it is a
// load cell, with one single-segment wheat stem posed on it: the static contact force at t = 0
// for a given contact law and plate resolution (physics.md §2 "Contact geometry").
#include <filesystem>
#include <string>

#include "core/vec.hpp"

namespace stemsim::test {

constexpr double kStemDiameter = 3.5e-3;  // m
constexpr double kStemLength = 0.01;      // m, one segment
constexpr double kPlateSize = 0.1;        // m, square

/// Contact blocks (interface.md) used by the plate tests.
inline const std::string kLinearLaw = "{model: linear, k: 2.0e5}";  // N/m
constexpr double kLinearK = 2.0e5;                                  // N/m
/// Plastic law with a straight virgin table: f = kPlasticKe d (N/m), elastic below 1 mm.
inline const std::string kPlasticLaw =
    "{model: plastic, loading: {table: {deformation: [0, 1.0e-3], force_per_length: [0, 9000]}}}";
constexpr double kPlasticKe = 9.0e6;  // N/m^2

struct PlateContact {
  Vec3 on_plate = Vec3::Zero();  // N, load cell of the plate (force the stem exerts on it)
  Vec3 on_stem = Vec3::Zero();   // N, state.force of the stem segment
};

/// The head of a scenario on that rig (write_flat_plate_rig): its name, the held plate, and the
/// start of the wheat material (wall density 1500 kg/m^3, E 5 GPa); the caller goes on with the
/// material's other keys, indented four spaces, and the rest of the scenario.
std::string flat_plate_scenario_head(const std::string& name);

/// A scenario on that rig: one single-segment wheat straw (kStemDiameter, kStemLength, wall
/// 0.5 mm) from `start` along unit `direction`, its contact block against steel `law`, more
/// wheat material keys `material_extra` (indented four spaces, each line ending in a newline)
/// and the `simulation:` keys `simulation` (indented two spaces).
std::string one_segment_plate_scenario(const std::string& name, const std::string& law,
                                       const Vec3& start, const Vec3& direction,
                                       const std::string& material_extra, const std::string& simulation);

/// Writes `plate.obj` (an nx x ny grid of side `size`, m, centred at the origin, normal +z) and
/// `flat-plate.urdf` (that plate on the held prismatic joint `plate_mount`) into `dir`.
void write_flat_plate_rig(const std::filesystem::path& dir, double size, int nx, int ny);

/// Stem axis centre `centre` (m, world = plate frame), unit `direction`; the plate is an
/// nx x ny grid of 2 nx ny triangles centred at the origin.
PlateContact plate_contact(const std::string& law, int nx, int ny, const Vec3& centre,
                           const Vec3& direction);

}  // namespace stemsim::test
