#include "machine/welded_mesh.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "core/input_error.hpp"

namespace stemsim {

namespace {

Eigen::Matrix4d to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out(r, c) = static_cast<double>(m[r][c]);
  return out;
}

/// Appends the triangles of `node` and its children, node transforms accumulated in double.
void collect_node(const aiScene& scene, const aiNode& node, const Eigen::Matrix4d& parent_T,
                  const Vec3& scale, WeldedMesh& out) {
  const Eigen::Matrix4d T = parent_T * to_eigen(node.mTransformation);
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[i]];
    const int offset = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      const Eigen::Vector4d local(p.x, p.y, p.z, 1.0);  // float -> double at once
      out.vertices.push_back(scale.cwiseProduct((T * local).head<3>()));
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      out.triangles.push_back({offset + static_cast<int>(face.mIndices[0]),
                               offset + static_cast<int>(face.mIndices[1]),
                               offset + static_cast<int>(face.mIndices[2])});
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    collect_node(scene, *node.mChildren[c], T, scale, out);
}

struct CellKey {
  std::int64_t x, y, z;
  bool operator==(const CellKey&) const = default;
};

struct CellHash {
  std::size_t operator()(const CellKey& k) const {
    std::uint64_t h = static_cast<std::uint64_t>(k.x) * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<std::uint64_t>(k.y) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
    h ^= static_cast<std::uint64_t>(k.z) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
    return static_cast<std::size_t>(h);
  }
};

}  // namespace

WeldedMesh load_mesh(const std::filesystem::path& file, const Vec3& scale) {
  Assimp::Importer importer;
  // Without removing normals first, JoinIdenticalVertices keeps one vertex per face corner.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS,
                              aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                  aiComponent_COLORS | aiComponent_TEXCOORDS);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene =
      importer.ReadFile(file.string(), aiProcess_RemoveComponent | aiProcess_JoinIdenticalVertices |
                                           aiProcess_Triangulate | aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr)
    throw InputError(file.string(), 0, "", "a readable mesh file", importer.GetErrorString());

  WeldedMesh mesh;
  collect_node(*scene, *scene->mRootNode, Eigen::Matrix4d::Identity(), scale, mesh);
  const auto [lo, hi] = bounds(mesh);
  weld_vertices(mesh, 1e-9 * (hi - lo).norm());
  if (mesh.triangles.empty())
    throw InputError(file.string(), 0, "", "a mesh with triangles", "none");
  return mesh;
}

void weld_vertices(WeldedMesh& mesh, double tolerance) {
  // Hash grid of cell size `tolerance`: a vertex's partner lies in one of the 27 cells around.
  const double cell = tolerance > 0.0 ? tolerance : 1.0;
  auto key_of = [&](const Vec3& p, int dx, int dy, int dz) {
    return CellKey{static_cast<std::int64_t>(std::floor(p.x() / cell)) + dx,
                   static_cast<std::int64_t>(std::floor(p.y() / cell)) + dy,
                   static_cast<std::int64_t>(std::floor(p.z() / cell)) + dz};
  };
  std::unordered_map<CellKey, std::vector<int>, CellHash> grid;
  std::vector<Vec3> kept;
  std::vector<int> new_index(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vec3& p = mesh.vertices[i];
    int found = -1;
    for (int dx = -1; dx <= 1 && found < 0; ++dx)
      for (int dy = -1; dy <= 1 && found < 0; ++dy)
        for (int dz = -1; dz <= 1 && found < 0; ++dz) {
          auto it = grid.find(key_of(p, dx, dy, dz));
          if (it == grid.end()) continue;
          for (int candidate : it->second) {
            const double d = (kept[candidate] - p).norm();
            if (tolerance > 0.0 ? d <= tolerance : d == 0.0) {
              found = candidate;
              break;
            }
          }
        }
    if (found < 0) {
      found = static_cast<int>(kept.size());
      kept.push_back(p);
      grid[key_of(p, 0, 0, 0)].push_back(found);
    }
    new_index[i] = found;
  }
  std::vector<std::array<int, 3>> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    const std::array<int, 3> w{new_index[t[0]], new_index[t[1]], new_index[t[2]]};
    if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2]) continue;
    triangles.push_back(w);
  }
  mesh.vertices = std::move(kept);
  mesh.triangles = std::move(triangles);
}

WeldedMesh transformed(const WeldedMesh& mesh, const Eigen::Isometry3d& T) {
  WeldedMesh out = mesh;
  for (Vec3& v : out.vertices) v = T * v;
  return out;
}

void append_mesh(WeldedMesh& into, const WeldedMesh& part) {
  const int offset = static_cast<int>(into.vertices.size());
  into.vertices.insert(into.vertices.end(), part.vertices.begin(), part.vertices.end());
  for (const auto& t : part.triangles)
    into.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

double signed_volume(const WeldedMesh& mesh) {
  // V = 1/6 sum over triangles of a . (b x c)  (divergence theorem, origin as apex).
  double six_v = 0.0;
  for (const auto& t : mesh.triangles)
    six_v += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  return six_v / 6.0;
}

std::array<Vec3, 2> bounds(const WeldedMesh& mesh) {
  if (mesh.vertices.empty()) return {Vec3::Zero(), Vec3::Zero()};
  Vec3 lo = mesh.vertices.front(), hi = lo;
  for (const Vec3& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return {lo, hi};
}

}  // namespace stemsim
