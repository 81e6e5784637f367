#pragma once
// A model of one free wheat segment (D 3.5 mm, 5 mm long) built in code, without a scenario:
// what the mesh-quadrature tests integrate against a mesh.
#include "model/model.hpp"

namespace stemsim::test {

constexpr double kSegmentRadius = 1.75e-3;      // m
constexpr double kSegmentHalfLength = 2.5e-3;   // m

/// `free_ends`: bit 0 the end at s = 0, bit 1 the other (3: a one-segment stem, both free; 0:
/// a segment inside a stem, no end-contact points).
inline Model one_segment_model(std::uint8_t free_ends = 3) {
  Model m;
  m.stations_per_segment = 4;
  m.segments.mass = {1e-4};
  m.segments.inertia_body = {Vec3::Ones()};
  m.segments.half_length = {kSegmentHalfLength};
  m.segments.radius = {kSegmentRadius};
  m.segments.wall = {0.5e-3};
  m.segments.stem = {0};
  m.segments.index_in_stem = {0};
  m.segments.free_ends = {free_ends};
  m.segments.end_stiffness = {1e6};
  m.stems = {StemInfo{0, 1, 0, 0, 2.0 * kSegmentHalfLength, false}};
  return m;
}

}  // namespace stemsim::test
