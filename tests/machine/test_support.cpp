#include "test_support.hpp"

#include <string>

namespace stemsim::test {

void write_ascii_stl_box(const std::filesystem::path& file, const Vec3& lo, const Vec3& hi) {
  auto corner = [&](int bits) {
    return Vec3((bits & 1) ? hi.x() : lo.x(), (bits & 2) ? hi.y() : lo.y(),
                (bits & 4) ? hi.z() : lo.z());
  };
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  std::string text = "solid box\n";
  auto facet = [&](int a, int b, int c) {
    const Vec3 pa = corner(a), pb = corner(b), pc = corner(c);
    const Vec3 n = (pb - pa).cross(pc - pa).normalized();
    text += "facet normal " + std::to_string(n.x()) + " " + std::to_string(n.y()) + " " +
            std::to_string(n.z()) + "\n outer loop\n";
    for (const Vec3& p : {pa, pb, pc})
      text += "  vertex " + std::to_string(p.x()) + " " + std::to_string(p.y()) + " " +
              std::to_string(p.z()) + "\n";
    text += " endloop\nendfacet\n";
  };
  for (const auto& q : quads) {
    facet(q[0], q[1], q[2]);
    facet(q[0], q[2], q[3]);
  }
  text += "endsolid box\n";
  write_text(file, text);
}

}  // namespace stemsim::test
