#include "machine/urdf_machine.hpp"

#include <fmt/format.h>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <deque>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>

#include "core/input_error.hpp"
#include "machine/urdf_xml_locator.hpp"

namespace stemsim {

namespace {

/// Captures what urdfdom prints through console_bridge while it lives (console_bridge's
/// handler is global, hence the lock).
class ConsoleCapture : public console_bridge::OutputHandler {
 public:
  ConsoleCapture() : lock_(mutex()) { console_bridge::useOutputHandler(this); }
  ~ConsoleCapture() override { console_bridge::restorePreviousOutputHandler(); }
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR) return;  // warnings are not reasons
    if (!errors_.empty()) errors_ += "; ";
    errors_ += text;
  }
  const std::string& errors() const { return errors_; }

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  std::string errors_;
};

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Vec3(pose.position.x, pose.position.y, pose.position.z);
  T.linear() = Quat(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return T;
}

/// Everything a geometry conversion needs to blame the right place.
struct Context {
  std::string label;  // URDF path as given, for messages
  std::filesystem::path folder;
  const std::map<std::string, std::string>& packages;
  const UrdfXmlLocator& locator;
};

WeldedMesh geometry_mesh(const urdf::Geometry& geometry, const Context& ctx, const std::string& key,
                         int line) {
  switch (geometry.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(geometry);
      return make_box(Vec3(box.dim.x, box.dim.y, box.dim.z));
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(geometry);
      return make_cylinder(c.radius, c.length, kUrdfCylinderSides);
    }
    case urdf::Geometry::SPHERE:
      return make_sphere(static_cast<const urdf::Sphere&>(geometry).radius,
                         kUrdfSphereSubdivisions);
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(geometry);
      const std::filesystem::path path = resolve_mesh_path(m.filename, ctx.folder, ctx.packages);
      if (!std::filesystem::is_regular_file(path))
        throw InputError(ctx.label, line, key, "an existing mesh file",
                         "'" + m.filename + "' (" + path.string() + "), which does not exist");
      try {
        return load_mesh(path, Vec3(m.scale.x, m.scale.y, m.scale.z));
      } catch (const InputError& e) {
        throw InputError(ctx.label, line, key, "a readable mesh file", e.what());
      }
    }
  }
  throw InputError(ctx.label, line, key, "a box, cylinder, sphere or mesh", "unknown geometry");
}

MachineLink convert_link(const urdf::Link& link, const Context& ctx) {
  MachineLink out;
  out.name = link.name;
  // Collision geometry; visual only when a link has no collision element.
  const bool use_visual = link.collision_array.empty();
  const std::string element = use_visual ? "visual" : "collision";
  const std::size_t count = use_visual ? link.visual_array.size() : link.collision_array.size();
  for (std::size_t i = 0; i < count; ++i) {
    const urdf::GeometrySharedPtr geometry =
        use_visual ? link.visual_array[i]->geometry : link.collision_array[i]->geometry;
    const urdf::Pose& origin =
        use_visual ? link.visual_array[i]->origin : link.collision_array[i]->origin;
    if (!geometry) continue;
    static const char* kind_names[] = {"sphere", "box", "cylinder", "mesh"};
    std::string key = fmt::format("link[{}].{}", link.name, element);
    if (count > 1) key += "[" + std::to_string(i) + "]";
    key += std::string(".geometry.") + kind_names[geometry->type];
    const int line = ctx.locator.geometry_line(link.name, element, static_cast<int>(i));
    LinkShape shape{geometry_mesh(*geometry, ctx, key, line), to_isometry(origin)};
    append_mesh(out.mesh_in_link_frame, transformed(shape.mesh, shape.link_T_shape));
    out.shapes.push_back(std::move(shape));
  }
  out.inertial_line = ctx.locator.link_child_line(link.name, "inertial");
  if (link.inertial) {
    const urdf::Inertial& in = *link.inertial;
    LinkInertial inertial;
    inertial.mass = in.mass;
    inertial.link_T_com = to_isometry(in.origin);
    inertial.inertia << in.ixx, in.ixy, in.ixz,  //
        in.ixy, in.iyy, in.iyz,                   //
        in.ixz, in.iyz, in.izz;
    out.inertial = inertial;
  }
  return out;
}

MachineJoint convert_joint(const urdf::Joint& joint, const Context& ctx) {
  MachineJoint out;
  out.name = joint.name;
  out.parent_T_joint = to_isometry(joint.parent_to_joint_origin_transform);
  const std::string key = "joint[" + joint.name + "]";
  const double inf = std::numeric_limits<double>::infinity();
  switch (joint.type) {
    case urdf::Joint::FIXED:
      out.type = JointType::Fixed;
      return out;
    case urdf::Joint::PRISMATIC:
      out.type = JointType::Prismatic;
      break;
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS:
      out.type = JointType::Revolute;
      break;
    default:
      throw InputError(ctx.label, ctx.locator.joint_line(joint.name), key + ".type",
                       "fixed, prismatic, revolute or continuous", "another joint type");
  }
  const Vec3 axis(joint.axis.x, joint.axis.y, joint.axis.z);
  if (!(axis.norm() > 1e-12)) {
    std::ostringstream got;
    got << "xyz=\"" << axis.x() << " " << axis.y() << " " << axis.z() << "\"";
    throw InputError(ctx.label, ctx.locator.joint_child_line(joint.name, "axis"), key + ".axis",
                     "a non-zero axis", got.str());
  }
  out.axis = axis.normalized();
  out.lower = -inf;
  out.upper = inf;
  if (joint.type != urdf::Joint::CONTINUOUS && joint.limits) {
    out.lower = joint.limits->lower;
    out.upper = joint.limits->upper;
  }
  return out;
}

/// URDF <mimic>: each mimicking joint follows the joint its chain of mimics ends at,
/// q = multiplier q_source + offset, the chain's multipliers and offsets composed.
void resolve_mimics(const std::vector<urdf::JointConstSharedPtr>& joints, const Context& ctx,
                    MachineDescription& out) {
  const auto n = static_cast<int>(joints.size());
  for (int j = 0; j < n; ++j) {
    if (!joints[j]->mimic || out.joints[j].type == JointType::Fixed) continue;
    double multiplier = 1.0, offset = 0.0;
    int at = j;
    for (int hops = 0; joints[at]->mimic; ++hops) {
      const urdf::JointMimic& mimic = *joints[at]->mimic;
      // Errors name the <mimic> element that is wrong (the chain's link, not where it began).
      const std::string key = "joint[" + joints[at]->name + "].mimic.joint";
      const int line = ctx.locator.joint_child_line(joints[at]->name, "mimic");
      const int next = out.find_joint(mimic.joint_name);
      if (next < 0 || out.joints[next].type == JointType::Fixed) {
        throw InputError(ctx.label, line, key, "the name of a prismatic or revolute joint of the URDF",
                         next < 0 ? "\"" + mimic.joint_name + "\", no such joint"
                                  : "\"" + mimic.joint_name + "\", a fixed joint");
      }
      if (hops >= n) {
        throw InputError(ctx.label, line, key, "a chain of mimics that ends at a joint that mimics none",
                         "a cycle through \"" + mimic.joint_name + "\"");
      }
      offset += multiplier * mimic.offset;  // q_at = m_at q_next + o_at, composed from the start
      multiplier *= mimic.multiplier;
      at = next;
    }
    out.joints[j].mimic_of = at;
    out.joints[j].mimic_multiplier = multiplier;
    out.joints[j].mimic_offset = offset;
  }
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in || std::filesystem::is_directory(file))
    throw InputError(file.string(), 0, "", "a readable URDF file", "cannot open it");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

std::filesystem::path resolve_mesh_path(const std::string& filename,
                                        const std::filesystem::path& urdf_folder,
                                        const std::map<std::string, std::string>& packages) {
  const std::string package_scheme = "package://", file_scheme = "file://";
  if (filename.starts_with(package_scheme)) {
    const std::string rest = filename.substr(package_scheme.size());
    const std::size_t slash = rest.find('/');
    const std::string name = rest.substr(0, slash);
    const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
    const auto it = packages.find(name);
    const std::filesystem::path root =
        it != packages.end() ? std::filesystem::path(it->second) : urdf_folder.parent_path() / name;
    return (root / inside).lexically_normal();
  }
  std::filesystem::path path =
      filename.starts_with(file_scheme) ? filename.substr(file_scheme.size()) : filename;
  if (path.is_relative()) path = urdf_folder / path;
  return path.lexically_normal();
}

MachineDescription load_urdf(const std::filesystem::path& urdf,
                             const std::map<std::string, std::string>& packages) {
  const std::string label = urdf.string();
  const std::string xml = read_text(urdf);
  const UrdfXmlLocator locator(label, xml);  // throws on malformed XML, with its line

  urdf::ModelInterfaceSharedPtr model;
  std::string reason;
  {
    ConsoleCapture capture;
    model = urdf::parseURDF(xml);
    reason = capture.errors();
  }
  if (!model) {
    const UrdfXmlLocator::Mention m = locator.mentioned_element(reason);
    throw InputError(label, m.line, m.key, "a valid URDF",
                     reason.empty() ? "urdfdom rejected it" : reason);
  }

  MachineDescription out;
  out.file = std::filesystem::absolute(urdf).lexically_normal().string();
  const Context ctx{label, std::filesystem::absolute(urdf).parent_path(), packages, locator};

  // Breadth-first from the root: parents before children, siblings in urdfdom's (name) order.
  std::map<std::string, int> link_index;
  std::deque<urdf::LinkConstSharedPtr> queue{model->getRoot()};
  std::vector<urdf::JointConstSharedPtr> joints_in_order;
  while (!queue.empty()) {
    const urdf::LinkConstSharedPtr link = queue.front();
    queue.pop_front();
    link_index[link->name] = static_cast<int>(out.links.size());
    out.links.push_back(convert_link(*link, ctx));
    for (const urdf::JointSharedPtr& joint : link->child_joints) {
      joints_in_order.push_back(joint);
      queue.push_back(model->getLink(joint->child_link_name));
    }
  }
  for (const urdf::JointConstSharedPtr& joint : joints_in_order) {
    MachineJoint j = convert_joint(*joint, ctx);
    j.parent_link = link_index.at(joint->parent_link_name);
    j.child_link = link_index.at(joint->child_link_name);
    out.joints.push_back(std::move(j));
  }
  resolve_mimics(joints_in_order, ctx, out);
  out.root_link = 0;
  return out;
}

}  // namespace stemsim
