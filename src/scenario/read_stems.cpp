// `stems.<i>` (interface.md): a group of stems with geometry (constants or distributions,
// physics.md §1), placement, boundary conditions and initial motion.
#include <fmt/format.h>

#include "scenario/section_readers.hpp"

namespace stemsim {

namespace {

/// `at: start | end | fraction of the length in [0, 1]`.
double read_fraction(const YamlValue& value) {
  if (value.is_word("start")) return 0.0;
  if (value.is_word("end")) return 1.0;
  return value.number(Range::closed(0.0, 1.0));
}

PlacementSpec read_placement(const std::optional<YamlValue>& value, const SourceRef& group) {
  PlacementSpec p;
  p.source = group;
  if (!value) return p;
  p.source = value->source();
  const YamlMap m = value->map();
  const std::string type = m.required("type").choice({"line", "fill"});
  if (type == "line") {
    m.keys({"type", "start", "direction", "spacing", "offset_direction"});
    p.type = PlacementSpec::Type::Line;
    if (const auto v = m.optional("start")) p.start = v->vec3();
    if (const auto v = m.optional("direction")) p.direction = v->direction();
    p.spacing = m.number_or("spacing", Range::non_negative(), 0.0);
    if (const auto v = m.optional("offset_direction")) p.offset_direction = v->direction();
  } else {
    m.keys({"type", "region", "orientation", "direction"});
    p.type = PlacementSpec::Type::Fill;
    const YamlMap region = m.required("region").map();
    region.keys({"box"});
    p.region = read_box(region.required("box"));
    if (const auto v = m.optional("orientation")) {
      const std::string o = v->choice({"random", "aligned", "planar"});
      p.random_orientation = o == "random";
      p.planar_orientation = o == "planar";
      if (p.planar_orientation) p.direction = Vec3::UnitZ();  // the plane's normal by default
    }
    if (const auto v = m.optional("direction")) p.direction = v->direction();
  }
  return p;
}

SupportSpec read_support(const YamlValue& value) {
  const YamlMap m = value.map();
  m.keys({"at", "type"});
  SupportSpec s;
  s.at = read_fraction(m.required("at"));
  const std::string type = m.required("type").choice({"clamped", "pinned", "sliding"});
  s.type = type == "clamped"  ? SupportSpec::Type::Clamped
           : type == "pinned" ? SupportSpec::Type::Pinned
                              : SupportSpec::Type::Sliding;
  return s;
}

PointLoadSpec read_load(const YamlValue& value) {
  const YamlMap m = value.map();
  m.keys({"at", "force"});
  PointLoadSpec l;
  l.at = read_fraction(m.required("at"));
  l.force = m.required("force").vec3();
  return l;
}

}  // namespace

Box read_box(const YamlValue& value) {
  if (!value.is_list() || value.node().size() != 2)
    value.fail("a list of two corners [[x0, y0, z0], [x1, y1, z1]]");
  const auto corners = value.items();
  Box b{corners[0].vec3(), corners[1].vec3()};
  for (int i = 0; i < 3; ++i)
    if (!(b.hi[i] > b.lo[i])) corners[1].fail("a second corner above the first in x, y and z");
  return b;
}

StemGroupSpec read_stem_group(const YamlValue& value, const ReadContext& ctx) {
  const YamlMap m = value.map();
  m.keys({"material", "count", "length", "outer_diameter", "wall_thickness", "segments",
          "curvature", "curvature_direction", "taper", "damaged", "placement", "supports", "loads",
          "initial_velocity", "initial_angular_velocity"});
  StemGroupSpec g;
  g.source = value.source();
  const YamlValue material = m.required("material");
  g.material = material.text();
  if (!ctx.material_names.count(g.material)) {
    std::string names;
    for (const auto& n : ctx.material_names) names += (names.empty() ? "" : ", ") + n;
    material.fail("the name of a material defined under materials (" + names + ")");
  }
  // A group of no stems serves as the properties of a baler's charges (feed.stems.group).
  if (const auto v = m.optional("count")) g.count = v->integer(0, 10'000'000);
  if (const auto v = m.optional("segments")) g.segments = v->integer(1, 100'000);
  g.length = read_distribution(m.required("length"), Range::positive());
  g.outer_diameter = read_distribution(m.required("outer_diameter"), Range::positive());
  const YamlValue wall = m.required("wall_thickness");
  g.wall_thickness = read_distribution(wall, Range::positive());
  // A tube needs t < D/2 (inner radius R - t > 0). Checked on the nominal values; per-stem
  // draws are checked when stems are built.
  if (!(g.wall_thickness.nominal() < 0.5 * g.outer_diameter.nominal()))
    wall.fail(fmt::format("a wall thickness < outer_diameter / 2 = {} m",
                          0.5 * g.outer_diameter.nominal()));
  if (const auto v = m.optional("curvature")) g.curvature = read_distribution(*v, Range::any());
  if (const auto v = m.optional("curvature_direction")) g.curvature_direction = v->direction();
  if (const auto v = m.optional("taper")) g.taper = read_distribution(*v, Range::positive());
  if (const auto v = m.optional("damaged")) g.damaged = v->boolean();
  g.placement = read_placement(m.optional("placement"), g.source);
  if (g.placement.type == PlacementSpec::Type::Line && g.count > 1 && !(g.placement.spacing > 0))
    (m.has("placement") ? m.required("placement") : value)
        .fail(fmt::format("a line placement with spacing > 0 for {} stems", g.count));
  if (const auto v = m.optional("supports"))
    for (const auto& item : v->items()) g.supports.push_back(read_support(item));
  if (const auto v = m.optional("loads"))
    for (const auto& item : v->items()) g.loads.push_back(read_load(item));
  if (const auto v = m.optional("initial_velocity")) g.initial_velocity = v->vec3();
  if (const auto v = m.optional("initial_angular_velocity")) g.initial_angular_velocity = v->vec3();
  return g;
}

}  // namespace stemsim
