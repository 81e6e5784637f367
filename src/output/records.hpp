#pragma once
// Plain records handed to the output writers. They know nothing of the simulation model, so
// writers stay testable with hand-made data. SI units, world frame.
#include <array>
#include <string>
#include <vector>

#include "core/vec.hpp"

namespace stemsim {

/// One capsule segment of one stem, as written to stems.csv and the VTK series.
struct SegmentRecord {
  int stem = 0;            // stem index
  int segment = 0;         // segment index along the stem, 0 at the start
  Vec3 p0 = Vec3::Zero();  // m, world frame: start of the segment axis
  Vec3 p1 = Vec3::Zero();  // m, world frame: end of the segment axis
  double radius = 0.0;     // m, outer radius of the capsule
  double d_max = 0.0;      // m, largest contact deformation reached (physics.md §2)
  double d_p = 0.0;        // m, residual (plastic) deformation
  bool damaged = false;    // cracked/crushed (physics.md, damage)
};

/// A machine link surface in the world frame, for the VTK series.
struct SurfaceRecord {
  std::string link;                           // link name
  std::vector<Vec3> vertices;                 // m, world frame
  std::vector<std::array<int, 3>> triangles;  // vertex indices, counter-clockwise outward
};

/// One sensor sample of every moving link, as written to sensors.csv.
struct SensorSample {
  double time = 0.0;             // s
  std::vector<double> position;  // per link: m (prismatic) or rad (revolute), along its joint
  std::vector<Vec3> force;       // per link: N, world frame, exerted by the stems
  std::vector<Vec3> torque;      // per link: N m, world frame, about the link origin
  std::vector<double> extra;     // values of the log's extra columns (bulk.density, ...)
};

}  // namespace stemsim
