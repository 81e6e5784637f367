// `motion.<i>` (interface.md; physics.md §4): prescribed kinematic motion of a machine joint.
#include <fmt/format.h>

#include "scenario/section_readers.hpp"

namespace stemsim {

namespace {

MotionProfileSpec read_profile(const YamlValue& value, const std::filesystem::path& base_dir) {
  using Type = MotionProfileSpec::Type;
  const YamlMap m = value.map();
  MotionProfileSpec p;
  p.source = value.source();
  const std::string type =
      m.required("type").choice({"ramp", "cycles", "table", "crank", "hold", "force", "spring"});
  if (type == "ramp") {
    m.keys({"type", "velocity", "start_time"});
    p.type = Type::Ramp;
    p.velocity = m.number("velocity", Range::any());
  } else if (type == "cycles") {
    m.keys({"type", "velocity", "amplitudes", "start_time"});
    p.type = Type::Cycles;
    // The sign of the velocity is the direction of every stroke along the joint axis (a
    // press closes with a negative velocity); the amplitudes are magnitudes.
    const YamlValue velocity = m.required("velocity");
    p.velocity = velocity.number(Range::any());
    if (p.velocity == 0.0) {
      velocity.fail("a non-zero number (m/s or rad/s; its sign is the stroke direction)", "0");
    }
    p.amplitudes = m.required("amplitudes").numbers(Range::positive(), 1);
  } else if (type == "table") {
    m.keys({"type", "file"});
    p.type = Type::Table;
    p.table_file = resolve_path(m.required("file"), base_dir, true).string();
    read_motion_table(p.table_file, p);
  } else if (type == "crank") {
    m.keys({"type", "radius", "rod", "rpm", "phase", "start_time"});
    p.type = Type::Crank;
    p.radius = m.number("radius", Range::positive());
    p.rod = m.number("rod", Range::above(p.radius));
    p.rpm = m.number("rpm", Range::positive());
    p.phase = m.number_or("phase", Range::any(), 0.0);
  } else if (type == "force") {
    // A load-driven joint (README "Load-driven joints"): a constant force along +axis.
    m.keys({"type", "force"});
    p.type = Type::Force;
    p.force = m.number("force", Range::any());  // numbers are finite (YamlValue::number)
    return p;
  } else if (type == "spring") {
    // A load-driven joint: force = preload - k q - damping qdot along +axis.
    m.keys({"type", "k", "damping", "preload"});
    p.type = Type::Spring;
    p.k = m.number("k", Range::non_negative());
    p.damping = m.number_or("damping", Range::non_negative(), 0.0);
    p.preload = m.number_or("preload", Range::any(), 0.0);
    return p;
  } else {
    m.keys({"type"});
    p.type = Type::Hold;
  }
  p.start_time = m.number_or("start_time", Range::non_negative(), 0.0);
  return p;
}

}  // namespace

MotionSpec read_motion(const YamlValue& value, const std::filesystem::path& base_dir) {
  const YamlMap m = value.map();
  m.keys({"joint", "profile"});
  MotionSpec s;
  s.source = value.source();
  s.joint = m.text("joint");
  if (s.joint.empty()) m.required("joint").fail("a joint name");
  s.profile = read_profile(m.required("profile"), base_dir);
  return s;
}

}  // namespace stemsim
