#pragma once
// A machine link's mesh held by Bullet (btBvhTriangleMeshShape, double build) for candidate
// triangles: the triangles whose bounds overlap a box in the link frame
// (dependency-notes.md: processAllTriangles with the AABB in the mesh's local frame).
#include <memory>
#include <vector>

#include "geometry/triangle_mesh.hpp"

namespace stemsim {

class LinkMeshBvh {
 public:
  explicit LinkMeshBvh(std::shared_ptr<const TriangleMesh> mesh);
  ~LinkMeshBvh();
  LinkMeshBvh(const LinkMeshBvh&) = delete;
  LinkMeshBvh& operator=(const LinkMeshBvh&) = delete;

  /// Appends to `out` (cleared first) the triangles overlapping [lo, hi] (link frame, m),
  /// sorted for determinism. Thread-safe (read-only traversal).
  void candidates(const Vec3& lo, const Vec3& hi, std::vector<int>& out) const;
  const TriangleMesh& mesh() const { return *mesh_; }

 private:
  struct Bullet;
  std::shared_ptr<const TriangleMesh> mesh_;
  std::unique_ptr<Bullet> bullet_;
};

}  // namespace stemsim
