#include "feed/stroke_log.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "output/svg_plot.hpp"

namespace stemsim {

namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;

nlohmann::json number_or_null(double x, bool valid) {
  return valid && std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}

}  // namespace

StrokeRecord* StrokeLog::current(const State& state) {
  // The same tolerance as the feed's: a charge due within half a step has arrived.
  const int stroke = schedule_.charges_due(state.motion_time, 0.5 * state.time_step);
  if (stroke == 0) return nullptr;
  while (static_cast<int>(strokes_.size()) < stroke) {
    if (!strokes_.empty()) strokes_.back().end = state.time;
    StrokeRecord r;
    r.stroke = static_cast<int>(strokes_.size()) + 1;
    r.start = state.time;
    strokes_.push_back(r);
  }
  return &strokes_.back();
}

void StrokeLog::observe(const Model& model, const State& state, const BulkMeter& meter,
                        const std::vector<Eigen::Isometry3d>& poses, const Vec3& link_force) {
  StrokeRecord* r = current(state);
  const double angle = schedule_.angle_from_retracted(state.motion_time);
  if (!r) {
    last_angle_ = angle;
    return;
  }
  r->end = state.time;
  r->stems = static_cast<int>(model.stems.size());
  const Vec3 n = meter.chamber_direction(model, poses);
  const double force = -link_force.dot(n);  // N, the stems pushing the plunger back
  if (force > r->peak_force) {
    r->peak_force = force;
    r->peak_angle = angle * kDegrees;
  }
  const bool front_passed = last_angle_ < std::numbers::pi && angle >= std::numbers::pi;
  last_angle_ = angle;
  if (r->reached_front || !front_passed) return;
  r->reached_front = true;
  const Vec3 face = poses[meter.link()].translation();
  const double chamber = height_at_zero_ - meter.read(model, state, poses, link_force).travel;  // m
  const SegmentParams& seg = model.segments;
  double reach = 0.0, mass = 0.0;  // m, kg
  std::vector<char> out(model.stems.size(), 0);
  for (std::size_t i = 0; i < seg.size(); ++i) {
    const double ahead = (state.position[i] - face).dot(n);
    if (!(ahead > 0.0)) continue;
    if (ahead > chamber) {
      out[seg.stem[i]] = 1;
      continue;
    }
    const Vec3 axis = state.orientation[i] * Vec3::UnitX();
    reach = std::max(reach, ahead + seg.half_length[i] * std::abs(axis.dot(n)) + seg.radius[i]);
    mass += seg.mass[i] / model.mass_scaling;
  }
  r->ejected = static_cast<int>(std::count(out.begin(), out.end(), 1));
  r->bale_length = reach;
  r->bale_density = reach > 0.0 ? mass / (area_ * reach) : 0.0;
  std::size_t damaged = 0;
  for (const std::uint8_t d : state.damaged) damaged += d != 0;
  r->damaged_fraction =
      state.damaged.empty() ? 0.0 : static_cast<double>(damaged) / static_cast<double>(state.damaged.size());
}

void StrokeLog::sample(const Model& model, const State& state, const BulkMeter& meter,
                       const std::vector<Eigen::Isometry3d>& poses, const Vec3& link_force) {
  StrokeRecord* r = current(state);
  if (!r) return;
  r->angle_deg.push_back(schedule_.angle_from_retracted(state.motion_time) * kDegrees);
  r->force.push_back(-link_force.dot(meter.chamber_direction(model, poses)));
}

nlohmann::json StrokeLog::summary() const {
  nlohmann::json list = nlohmann::json::array();
  for (const StrokeRecord& r : strokes_) {
    list.push_back({{"stroke", r.stroke},
                    {"start", r.start},
                    {"end", r.end},
                    {"stems", r.stems},
                    {"peak_force", r.peak_force},
                    {"peak_angle_deg", r.peak_angle},
                    {"bale_length", number_or_null(r.bale_length, r.reached_front)},
                    {"bale_density", number_or_null(r.bale_density, r.reached_front)},
                    {"damaged_fraction", number_or_null(r.damaged_fraction, r.reached_front)},
                    {"ejected", r.ejected},
                    {"complete", r.reached_front}});
  }
  return list;
}

void StrokeLog::write_plots(const std::filesystem::path& out_dir) const {
  if (strokes_.empty()) return;
  PlotSpec force;
  force.title = "plunger force vs crank angle, one curve per stroke";
  force.x_label = "crank angle from the retracted dead centre (deg)";
  force.y_label = "force of the stems on the plunger (N)";
  for (const StrokeRecord& r : strokes_)
    force.series.push_back({fmt::format("stroke {} ({} stems)", r.stroke, r.stems), r.angle_deg,
                            r.force, PlotSeries::Style::Line});
  write_svg(out_dir / "plunger_force_crank_angle.svg", svg_line_plot(force));
  PlotSpec density;
  density.title = "bale density after each stroke (at the front dead centre)";
  density.x_label = "stroke";
  density.y_label = "bale density (kg/m^3)";
  PlotSeries bale{"bale density", {}, {}, PlotSeries::Style::LineAndMarkers};
  for (const StrokeRecord& r : strokes_) {
    if (!r.reached_front) continue;
    bale.x.push_back(r.stroke);
    bale.y.push_back(r.bale_density);
  }
  density.series.push_back(bale);
  write_svg(out_dir / "bale_density_strokes.svg", svg_line_plot(density));
}

nlohmann::json StrokeLog::save() const {
  nlohmann::json list = nlohmann::json::array();
  for (const StrokeRecord& r : strokes_) {
    list.push_back({{"stroke", r.stroke}, {"start", r.start}, {"end", r.end},
                    {"peak_force", r.peak_force}, {"peak_angle", r.peak_angle},
                    {"reached_front", r.reached_front}, {"bale_length", r.bale_length},
                    {"bale_density", r.bale_density}, {"damaged_fraction", r.damaged_fraction},
                    {"stems", r.stems}, {"ejected", r.ejected}, {"angle_deg", r.angle_deg},
                    {"force", r.force}});
  }
  return {{"last_angle", last_angle_}, {"strokes", list}};
}

void StrokeLog::restore(const nlohmann::json& j) {
  last_angle_ = j.at("last_angle").get<double>();
  strokes_.clear();
  for (const auto& e : j.at("strokes")) {
    StrokeRecord r;
    r.stroke = e.at("stroke").get<int>();
    r.start = e.at("start").get<double>();
    r.end = e.at("end").get<double>();
    r.peak_force = e.at("peak_force").get<double>();
    r.peak_angle = e.at("peak_angle").get<double>();
    r.reached_front = e.at("reached_front").get<bool>();
    r.bale_length = e.at("bale_length").get<double>();
    r.bale_density = e.at("bale_density").get<double>();
    r.damaged_fraction = e.at("damaged_fraction").get<double>();
    r.stems = e.at("stems").get<int>();
    r.ejected = e.at("ejected").get<int>();
    r.angle_deg = e.at("angle_deg").get<std::vector<double>>();
    r.force = e.at("force").get<std::vector<double>>();
    strokes_.push_back(std::move(r));
  }
}

}  // namespace stemsim
