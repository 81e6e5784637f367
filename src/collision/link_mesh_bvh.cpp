#include "collision/link_mesh_bvh.hpp"

#include <btBulletCollisionCommon.h>

#include <algorithm>

namespace stemsim {

struct LinkMeshBvh::Bullet {
  std::vector<btScalar> vertices;  // x, y, z per vertex (double build)
  std::vector<int> indices;
  std::unique_ptr<btTriangleIndexVertexArray> array;
  std::unique_ptr<btBvhTriangleMeshShape> shape;
};

namespace {
class CollectTriangles : public btTriangleCallback {
 public:
  explicit CollectTriangles(std::vector<int>& out) : out_(out) {}
  void processTriangle(btVector3*, int, int triangle_index) override { out_.push_back(triangle_index); }

 private:
  std::vector<int>& out_;
};
}  // namespace

LinkMeshBvh::LinkMeshBvh(std::shared_ptr<const TriangleMesh> mesh)
    : mesh_(std::move(mesh)), bullet_(std::make_unique<Bullet>()) {
  Bullet& b = *bullet_;
  for (const Vec3& v : mesh_->vertices()) {
    b.vertices.insert(b.vertices.end(), {v.x(), v.y(), v.z()});
  }
  for (const auto& t : mesh_->triangles()) b.indices.insert(b.indices.end(), {t[0], t[1], t[2]});
  b.array = std::make_unique<btTriangleIndexVertexArray>(
      mesh_->triangle_count(), b.indices.data(), static_cast<int>(3 * sizeof(int)),
      mesh_->vertex_count(), b.vertices.data(), static_cast<int>(3 * sizeof(btScalar)));
  b.shape = std::make_unique<btBvhTriangleMeshShape>(b.array.get(), true, true);
}

LinkMeshBvh::~LinkMeshBvh() = default;

void LinkMeshBvh::candidates(const Vec3& lo, const Vec3& hi, std::vector<int>& out) const {
  out.clear();
  CollectTriangles cb(out);
  bullet_->shape->processAllTriangles(&cb, btVector3(lo.x(), lo.y(), lo.z()),
                                      btVector3(hi.x(), hi.y(), hi.z()));
  std::sort(out.begin(), out.end());
}

}  // namespace stemsim
