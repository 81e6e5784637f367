#pragma once
// Loads a machine from a URDF file (physics.md §4) through urdfdom, with meshes through assimp.
#include <filesystem>
#include <map>
#include <string>

#include "machine/machine_description.hpp"

namespace stemsim {

/// Facets of tessellated URDF <cylinder> primitives (divisible by 4: exact extremes in x, y).
inline constexpr int kUrdfCylinderSides = 48;
/// Icosphere subdivisions of URDF <sphere> primitives (1280 triangles).
inline constexpr int kUrdfSphereSubdivisions = 3;

/// Reads the URDF. Collision elements give each link's shapes (visual elements when a link has
/// no collision element); <mesh> files via load_mesh with the URDF `scale`, <box>, <cylinder>,
/// <sphere> tessellated. <inertial> (mass, origin, inertia) is kept per link as given
/// (checked where a load-driven joint needs it: load_driven_joint.hpp). Joints: fixed, prismatic, revolute (continuous = revolute with
/// infinite limits); axes normalised. Links and joints ordered root first, parents before
/// children (siblings by joint name).
/// Errors throw InputError(urdf, line, element, expected, got), e.g. key
/// "link[top_plate].collision.geometry.mesh" for a missing mesh file, "joint[slide].axis" for a
/// zero axis; malformed XML gives the parser's line and reason; other urdfdom rejections give
/// urdfdom's message (and the element it names, if any).
MachineDescription load_urdf(const std::filesystem::path& urdf,
                             const std::map<std::string, std::string>& packages = {});

/// Where a URDF mesh filename points: "package://name/rest" -> packages[name]/rest, or
/// <urdf folder>/../name/rest when name is not in `packages`; "file:///abs" -> /abs;
/// a relative path -> <urdf folder>/path; an absolute path as is. Lexically normalised.
std::filesystem::path resolve_mesh_path(const std::string& filename,
                                        const std::filesystem::path& urdf_folder,
                                        const std::map<std::string, std::string>& packages);

}  // namespace stemsim
