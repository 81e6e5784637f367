#include "app/output_records.hpp"

#include <algorithm>

#include "model/machine_model.hpp"

namespace stemsim {

std::vector<SegmentRecord> segment_records(const Simulation& sim) {
  const Model& m = sim.model();
  const State& s = sim.state();
  const int k = m.stations_per_segment;
  std::vector<SegmentRecord> out(m.segments.size());
  for (std::size_t i = 0; i < m.segments.size(); ++i) {
    SegmentRecord& r = out[i];
    r.stem = m.segments.stem[i];
    r.segment = m.segments.index_in_stem[i];
    const Vec3 half = s.orientation[i] * Vec3(m.segments.half_length[i], 0, 0);
    r.p0 = s.position[i] - half;
    r.p1 = s.position[i] + half;
    r.radius = m.segments.radius[i];
    for (int q = 0; q < k; ++q) {
      const int station = static_cast<int>(i) * k + q;
      r.d_max = std::max(r.d_max, s.d_max[station]);
      r.d_p = std::max(r.d_p, sim.residual_deformation(station));
      r.damaged = r.damaged || s.damaged[station];
    }
  }
  return out;
}

double damaged_length_fraction(const Model& m, const State& s) {
  double damaged = 0.0, total = 0.0;
  const int k = m.stations_per_segment;
  for (std::size_t i = 0; i < m.segments.size(); ++i) {
    const double station_length = 2.0 * m.segments.half_length[i] / k;
    for (int q = 0; q < k; ++q) {
      total += station_length;
      if (s.damaged[i * k + q]) damaged += station_length;
    }
  }
  return total > 0.0 ? damaged / total : 0.0;
}

std::vector<SurfaceRecord> surface_records(const Simulation& sim) {
  std::vector<SurfaceRecord> out;
  const auto& machine = sim.model().machine;
  if (!machine) return out;
  const auto& poses = sim.link_poses();
  for (std::size_t l = 0; l < machine->description.links.size(); ++l) {
    const auto& mesh = machine->link_mesh[l];
    if (!mesh || l >= poses.size()) continue;
    SurfaceRecord r;
    r.link = machine->description.links[l].name;
    r.vertices.reserve(mesh->vertices().size());
    for (const Vec3& v : mesh->vertices()) r.vertices.push_back(poses[l] * v);
    r.triangles = mesh->triangles();
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace stemsim
