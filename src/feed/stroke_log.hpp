#pragma once
// What a baler run reports per stroke (interface.md "Bulk, baler and restart", README "Square
// baler"): summary.json `strokes: [{peak_force, bale_length, bale_density, damaged_fraction,
// ...}]`, the plunger force against crank angle (one curve per stroke) and the bale density
// per stroke. Stroke n runs from the arrival of charge n-1 to that of charge n.
//   peak_force: the largest force of the stems on the plunger along the chamber direction n
//     (N, every step of the stroke);
//   bale_length: at the stroke's front dead centre (the plunger furthest in), how far the
//     stems reach ahead of the plunger face: max over segments in the chamber (ahead of the
//     face, centre short of the chamber's end at bulk.height_at_zero - travel) of
//     (c - face) . n + h |a . n| + r (centre c, half length h, axis a, radius r), m;
//   ejected: stems with a segment centre past the chamber's end (out of the machine), not in
//     the bale;
//   bale_density: the true mass of those segments / (bulk.area bale_length), kg/m^3;
//   damaged_fraction: damaged history nodes / all nodes (the damaged share of the stems'
//     length, all stems), at the front dead centre.
#include <filesystem>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "bulk/bulk_meter.hpp"
#include "feed/feed_schedule.hpp"
#include "model/model.hpp"
#include "model/state.hpp"

namespace stemsim {

struct StrokeRecord {
  int stroke = 0;                 // 1, 2, ...
  double start = 0.0, end = 0.0;  // s (run time)
  double peak_force = 0.0;        // N
  double peak_angle = 0.0;        // deg from the retracted dead centre
  bool reached_front = false;     // the front dead centre was passed (the values below are set)
  double bale_length = 0.0;       // m
  double bale_density = 0.0;      // kg/m^3
  double damaged_fraction = 0.0;
  int stems = 0;                  // stems in the machine during the stroke
  int ejected = 0;                // stems past the chamber's end at the front dead centre
  std::vector<double> angle_deg, force;  // the curve, at the output records
};

class StrokeLog {
 public:
  StrokeLog(const FeedSchedule& schedule, const BulkSpec& bulk)
      : schedule_(schedule), area_(bulk.area), height_at_zero_(bulk.height_at_zero) {}

  /// After every step: the force on the plunger (N, world) and the poses of now.
  void observe(const Model& model, const State& state, const BulkMeter& meter,
               const std::vector<Eigen::Isometry3d>& poses, const Vec3& link_force);
  /// At every output record: a point of the stroke's force curve.
  void sample(const Model& model, const State& state, const BulkMeter& meter,
              const std::vector<Eigen::Isometry3d>& poses, const Vec3& link_force);

  const std::vector<StrokeRecord>& strokes() const { return strokes_; }
  /// summary.json `strokes` (the stroke under way, if any, marked complete: false).
  nlohmann::json summary() const;
  /// plunger_force_crank_angle.svg and bale_density_strokes.svg in out_dir.
  void write_plots(const std::filesystem::path& out_dir) const;

  nlohmann::json save() const;
  void restore(const nlohmann::json& saved);

 private:
  StrokeRecord* current(const State& state);

  FeedSchedule schedule_;
  double area_ = 0.0;           // m^2
  double height_at_zero_ = 0.0; // m, chamber length ahead of the face at joint position 0
  double last_angle_ = 0.0;     // rad from retracted, at the last observation
  std::vector<StrokeRecord> strokes_;
};

}  // namespace stemsim
