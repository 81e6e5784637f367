// `feed` (interface.md "Bulk, baler and restart", README "Square baler"): the charges a baler
// is fed with, one per crank revolution while the plunger is retracted.
#include <fmt/format.h>

#include "scenario/section_readers.hpp"

namespace stemsim {

FeedSpec read_feed(const YamlValue& value, int group_count) {
  const YamlMap m = value.map();
  m.keys({"joint", "stems", "region", "orientation", "direction", "velocity"});
  FeedSpec f;
  f.source = value.source();
  f.joint = m.text("joint");
  if (f.joint.empty()) m.required("joint").fail("the name of the crank-driven joint, e.g. plunger_crank");
  const YamlMap stems = m.required("stems").map();
  stems.keys({"group", "count"});
  const YamlValue group = stems.required("group");
  f.group = group.integer(0, std::max(group_count - 1, 0));
  f.count = stems.required("count").integer(1, 10'000'000);
  PlacementSpec& p = f.placement;
  p.type = PlacementSpec::Type::Fill;
  p.source = m.required("region").source();
  const YamlMap region = m.required("region").map();
  region.keys({"box"});
  p.region = read_box(region.required("box"));
  // A charge lies flat by default, as a pickup and packer deliver it.
  p.random_orientation = false;
  p.planar_orientation = true;
  p.direction = Vec3::UnitZ();
  if (const auto v = m.optional("orientation")) {
    const std::string o = v->choice({"random", "aligned", "planar"});
    p.random_orientation = o == "random";
    p.planar_orientation = o == "planar";
  }
  if (const auto v = m.optional("direction")) p.direction = v->direction();
  if (const auto v = m.optional("velocity")) f.velocity = v->vec3();
  return f;
}

}  // namespace stemsim
