#include "output/vtk_xml.hpp"

#include <algorithm>

#include <fmt/format.h>

#include <stdexcept>

#include "output/number_format.hpp"

namespace stemsim {
namespace {

// One <DataArray> with values separated by spaces; `format_value` turns an element into text.
template <typename Range, typename Format>
std::string data_array(const char* type, const char* name, int components, const Range& values,
                       Format format_value) {
  std::string out = fmt::format("        <DataArray type=\"{}\"", type);
  if (name != nullptr) out += fmt::format(" Name=\"{}\"", name);
  out += fmt::format(" NumberOfComponents=\"{}\" format=\"ascii\">\n", components);
  std::string line = "         ";
  for (const auto& v : values) {
    line += ' ' + format_value(v);
    if (line.size() > 90) {
      out += line + '\n';
      line = "         ";
    }
  }
  if (line.size() > 9) out += line + '\n';
  out += "        </DataArray>\n";
  return out;
}

std::string as_int(long long v) { return std::to_string(v); }

std::string points_array(const std::vector<Vec3>& points) {
  std::vector<double> flat;
  flat.reserve(points.size() * 3);
  for (const Vec3& p : points) flat.insert(flat.end(), {p.x(), p.y(), p.z()});
  return data_array("Float64", nullptr, 3, flat, exact_number);
}

std::string file_head(double time) {
  return "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n"
         "  <PolyData>\n"
         "    <FieldData>\n"
         "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
         "format=\"ascii\">\n        " +
         exact_number(time) +
         "\n      </DataArray>\n"
         "    </FieldData>\n";
}

// Text safe inside an XML comment (no "--").
std::string xml_comment_text(std::string text) {
  for (std::size_t i = text.find("--"); i != std::string::npos; i = text.find("--", i)) {
    text[i + 1] = '_';
  }
  return text;
}

const char* kFileTail = "    </Piece>\n  </PolyData>\n</VTKFile>\n";

}  // namespace

std::string format_stems_vtp(double time, const std::vector<SegmentRecord>& segments) {
  const std::size_t n = segments.size();
  std::vector<Vec3> points;
  std::vector<double> radius, d_max, d_p;
  std::vector<long long> damaged, stem, segment, connectivity, offsets;
  points.reserve(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const SegmentRecord& s = segments[i];
    points.push_back(s.p0);
    points.push_back(s.p1);
    for (int end = 0; end < 2; ++end) {
      radius.push_back(s.radius);
      d_max.push_back(s.d_max);
      d_p.push_back(s.d_p);
      damaged.push_back(s.damaged ? 1 : 0);
    }
    stem.push_back(s.stem);
    segment.push_back(s.segment);
    connectivity.push_back(static_cast<long long>(2 * i));
    connectivity.push_back(static_cast<long long>(2 * i + 1));
    offsets.push_back(static_cast<long long>(2 * i + 2));
  }
  std::string out = file_head(time);
  out += fmt::format(
      "    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"0\" NumberOfLines=\"{}\" "
      "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n",
      2 * n, n);
  out += "      <PointData Scalars=\"d_max\">\n";
  out += data_array("Float64", "radius", 1, radius, exact_number);
  out += data_array("Float64", "d_max", 1, d_max, exact_number);
  out += data_array("Float64", "d_p", 1, d_p, exact_number);
  out += data_array("Int32", "damaged", 1, damaged, as_int);
  out += "      </PointData>\n      <CellData Scalars=\"stem\">\n";
  out += data_array("Int32", "stem", 1, stem, as_int);
  out += data_array("Int32", "segment", 1, segment, as_int);
  out += "      </CellData>\n      <Points>\n";
  out += points_array(points);
  out += "      </Points>\n      <Lines>\n";
  out += data_array("Int64", "connectivity", 1, connectivity, as_int);
  out += data_array("Int64", "offsets", 1, offsets, as_int);
  out += "      </Lines>\n";
  return out + kFileTail;
}

std::string format_links_vtp(double time, const std::vector<SurfaceRecord>& surfaces, int first_link_id) {
  std::vector<Vec3> points;
  std::vector<long long> link_id, connectivity, offsets;
  for (std::size_t l = 0; l < surfaces.size(); ++l) {
    const SurfaceRecord& s = surfaces[l];
    const auto base = static_cast<long long>(points.size());
    const auto count = static_cast<long long>(s.vertices.size());
    points.insert(points.end(), s.vertices.begin(), s.vertices.end());
    for (const auto& tri : s.triangles) {
      for (int v : tri) {
        if (v < 0 || v >= count) {
          throw std::invalid_argument(fmt::format(
              "link '{}': triangle vertex index {} outside 0..{}", s.link, v, count - 1));
        }
        connectivity.push_back(base + v);
      }
      offsets.push_back(static_cast<long long>(connectivity.size()));
      link_id.push_back(first_link_id + static_cast<long long>(l));
    }
  }
  std::string out = file_head(time);
  for (std::size_t l = 0; l < surfaces.size(); ++l) {
    out += fmt::format("    <!-- link_id {}: {} -->\n", first_link_id + static_cast<long long>(l),
                       xml_comment_text(surfaces[l].link));
  }
  out += fmt::format(
      "    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"0\" NumberOfLines=\"0\" "
      "NumberOfStrips=\"0\" NumberOfPolys=\"{}\">\n",
      points.size(), offsets.size());
  out += "      <CellData Scalars=\"link_id\">\n";
  out += data_array("Int32", "link_id", 1, link_id, as_int);
  out += "      </CellData>\n      <Points>\n";
  out += points_array(points);
  out += "      </Points>\n      <Polys>\n";
  out += data_array("Int64", "connectivity", 1, connectivity, as_int);
  out += data_array("Int64", "offsets", 1, offsets, as_int);
  out += "      </Polys>\n";
  return out + kFileTail;
}

std::string format_pvd(const std::vector<std::pair<double, std::string>>& timesteps,
                       std::size_t parts_per_step) {
  std::string out =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  const std::size_t parts = std::max<std::size_t>(parts_per_step, 1);
  for (std::size_t i = 0; i < timesteps.size(); ++i) {
    out += fmt::format("    <DataSet timestep=\"{}\" group=\"\" part=\"{}\" file=\"{}\"/>\n",
                       exact_number(timesteps[i].first), i % parts, timesteps[i].second);
  }
  return out + "  </Collection>\n</VTKFile>\n";
}

}  // namespace stemsim
