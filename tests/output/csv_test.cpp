// stems.csv and sensors.csv: exact headers (interface.md "Outputs") and 17-digit round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#include "output/sensors_csv.hpp"
#include "output/stems_csv.hpp"
#include "test_util.hpp"

namespace stemsim {
namespace {

using test::split;

// Numbers whose shortest exact text needs all 17 digits, plus extremes.
const double kAwkward[] = {
    0.1,  1.0 / 3.0,         M_PI, -2.5e10, 1e-300, 5e-324, std::nextafter(1.0, 2.0),
    -0.0, 123456789.12345678};

double parse(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  EXPECT_EQ(*end, '\0') << "trailing text in '" << text << "'";
  return v;
}

TEST(StemsCsv, HeaderIsTheOneInInterfaceMd) {
  const auto lines = split(format_stems_csv({}), '\n');
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0], "stem,segment,x0,y0,z0,x1,y1,z1,d_max,d_p,damaged");
}

TEST(StemsCsv, NumbersRoundTripBitExactly) {
  std::vector<SegmentRecord> records;
  const int n = static_cast<int>(std::size(kAwkward));
  for (int i = 0; i < n; ++i) {
    SegmentRecord r;
    r.stem = i / 3;
    r.segment = i % 3;
    const auto a = [&](int k) { return kAwkward[(i + k) % n] * (k + 1); };
    r.p0 = Vec3(a(0), a(1), a(2));
    r.p1 = Vec3(a(3), a(4), a(5));
    r.d_max = a(6);
    r.d_p = a(7);
    r.damaged = i % 2 == 1;
    records.push_back(r);
  }
  const auto lines = split(format_stems_csv(records), '\n');
  ASSERT_EQ(lines.size(), records.size() + 1);
  for (std::size_t i = 0; i < records.size(); ++i) {
    const auto f = split(lines[i + 1], ',');
    ASSERT_EQ(f.size(), 11u) << lines[i + 1];
    const SegmentRecord& r = records[i];
    EXPECT_EQ(std::stoi(f[0]), r.stem);
    EXPECT_EQ(std::stoi(f[1]), r.segment);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(parse(f[2 + k]), r.p0[k]);
      EXPECT_EQ(parse(f[5 + k]), r.p1[k]);
    }
    EXPECT_EQ(parse(f[8]), r.d_max);
    EXPECT_EQ(parse(f[9]), r.d_p);
    EXPECT_EQ(f[10], r.damaged ? "1" : "0");
  }
}

SensorSample sample(double t, double pos0, Vec3 f0, double pos1, Vec3 f1) {
  SensorSample s;
  s.time = t;
  s.position = {pos0, pos1};
  s.force = {f0, f1};
  s.torque = {0.5 * f0, Vec3(t, -t, 1.0 / 3.0)};
  return s;
}

TEST(SensorsCsv, HeaderListsSevenColumnsPerLinkInOrder) {
  SensorLog log({"top_plate", "arm"});
  EXPECT_EQ(split(log.format(), '\n').at(0),
            "time,top_plate.position,top_plate.fx,top_plate.fy,top_plate.fz,top_plate.tx,"
            "top_plate.ty,top_plate.tz,arm.position,arm.fx,arm.fy,arm.fz,arm.tx,arm.ty,arm.tz");
}

TEST(SensorsCsv, NumbersRoundTripBitExactly) {
  SensorLog log({"top_plate", "arm"});
  log.add(sample(0.1, -1e-3 / 3.0, Vec3(M_PI, 0.1, -2.5e10), 0.7, Vec3(1e-300, 5e-324, -0.0)));
  log.add(sample(0.2, 1.0 / 7.0, Vec3(3, 4, 0), M_PI / 2, Vec3(-10, 0, 0)));
  const auto lines = split(log.format(), '\n');
  ASSERT_EQ(lines.size(), 3u);
  for (std::size_t row = 0; row < 2; ++row) {
    const SensorSample& s = log.samples()[row];
    const auto f = split(lines[row + 1], ',');
    ASSERT_EQ(f.size(), 15u);
    EXPECT_EQ(parse(f[0]), s.time);
    for (std::size_t link = 0; link < 2; ++link) {
      const std::size_t c = 1 + 7 * link;
      EXPECT_EQ(parse(f[c]), s.position[link]);
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(parse(f[c + 1 + k]), s.force[link][k]);
        EXPECT_EQ(parse(f[c + 4 + k]), s.torque[link][k]);
      }
    }
  }
}

TEST(SensorsCsv, PeakAxialForceIsLargestProjectionOnTheUnitAxis) {
  SensorLog log({"top_plate", "arm"});
  EXPECT_EQ(log.peak_axial_force(0, Vec3::UnitZ()), 0.0);  // no samples yet
  log.add(sample(0.0, 0, Vec3(3, 4, 0), 0, Vec3(1, 1, 1)));
  log.add(sample(0.1, 0, Vec3(-10, 0, 0), 0, Vec3(0, 0, -2)));
  EXPECT_DOUBLE_EQ(log.peak_axial_force(0, Vec3(2, 0, 0)), 10.0);  // axis length ignored
  EXPECT_DOUBLE_EQ(log.peak_axial_force(0, Vec3(0, -1, 0)), 4.0);
  EXPECT_DOUBLE_EQ(log.peak_axial_force(0, Vec3(1, 1, 0)), 10.0 / std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(log.peak_axial_force(1, Vec3(0, 0, 1)), 2.0);
  EXPECT_THROW(log.peak_axial_force(2, Vec3::UnitZ()), std::out_of_range);
  EXPECT_THROW(log.peak_axial_force(0, Vec3::Zero()), std::invalid_argument);
}

TEST(SensorsCsv, SampleWithWrongLinkCountIsRejected) {
  SensorLog log({"top_plate", "arm"});
  SensorSample s;
  s.position = {0.0};
  s.force = {Vec3::Zero()};
  s.torque = {Vec3::Zero()};
  EXPECT_THROW(log.add(s), std::invalid_argument);
  EXPECT_TRUE(log.samples().empty());
}

}  // namespace
}  // namespace stemsim
