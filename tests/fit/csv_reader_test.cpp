// Reading testing-machine exports: columns by name, units to SI, and bad files refused with
// the file, line and column (interface.md "Measurement CSV for stemsim fit").
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <optional>

#include "core/input_error.hpp"
#include "fit/column_header.hpp"
#include "fit/measurement_csv.hpp"

namespace stemsim {
namespace {

using ::testing::HasSubstr;

const std::string kFile = "test.csv";

std::optional<InputError> error_of(const std::string& text, const ColumnChoice& choice = {}) {
  try {
    parse_measurement_csv(text, kFile, choice);
  } catch (const InputError& e) {
    return e;
  }
  return std::nullopt;
}

TEST(ColumnHeader, SplitsNameAndUnit) {
  const ColumnHeader h = parse_column_header(" \"Extension (mm)\" ");
  EXPECT_EQ(h.text, "Extension (mm)");
  EXPECT_EQ(h.name, "extension");
  EXPECT_EQ(h.unit, "mm");
  const ColumnHeader b = parse_column_header("Compressive  load [kN]");
  EXPECT_EQ(b.name, "compressive load");
  EXPECT_EQ(b.unit, "kN");
  EXPECT_EQ(parse_column_header("force").unit, "");
}

TEST(ColumnHeader, UnitFactorsToSi) {
  EXPECT_DOUBLE_EQ(*unit_factor(Quantity::Length, "mm"), 1e-3);
  EXPECT_DOUBLE_EQ(*unit_factor(Quantity::Length, "um"), 1e-6);
  EXPECT_DOUBLE_EQ(*unit_factor(Quantity::Length, "m"), 1.0);
  EXPECT_DOUBLE_EQ(*unit_factor(Quantity::Length, ""), 1.0);
  EXPECT_DOUBLE_EQ(*unit_factor(Quantity::Force, "kN"), 1e3);
  EXPECT_DOUBLE_EQ(*unit_factor(Quantity::Force, "N"), 1.0);
  EXPECT_DOUBLE_EQ(*unit_factor(Quantity::Time, "ms"), 1e-3);
  EXPECT_FALSE(unit_factor(Quantity::Force, "mm").has_value());
  EXPECT_FALSE(unit_factor(Quantity::Length, "N").has_value());
}

TEST(MeasurementCsv, FindsUtmColumnsAndConvertsUnits) {
  const std::string text =
      "Time (s),Extension (mm),Load (N)\n"
      "0,0,0\n0.1,0.01,0.5\n0.2,0.02,1.0\n\n0.3,0.03,1.5\n0.4,0.04,2.0\n";
  const Measurement m = parse_measurement_csv(text, kFile);
  ASSERT_EQ(m.size(), 5u);
  EXPECT_DOUBLE_EQ(m.displacement[4], 0.04e-3);
  EXPECT_DOUBLE_EQ(m.force[4], 2.0);
  EXPECT_DOUBLE_EQ(m.time[3], 0.3);
  EXPECT_EQ(m.line[3], 6);  // the blank line 5 is skipped but counted
  EXPECT_EQ(m.displacement_column, "Extension (mm)");
  EXPECT_EQ(m.force_column, "Load (N)");
}

TEST(MeasurementCsv, OtherNamesAndUnits) {
  // Same physical data: 20 um = 0.02 mm = 2e-5 m, 0.003 kN = 3 N.
  const Measurement a = parse_measurement_csv(
      "Force (kN),Displacement (um)\n0,0\n0.001,10\n0.002,20\n0.003,30\n0.004,40\n", kFile);
  EXPECT_DOUBLE_EQ(a.force[3], 3.0);
  EXPECT_DOUBLE_EQ(a.displacement[2], 2e-5);
  EXPECT_TRUE(a.time.empty());
  // Plain names mean metres and newtons.
  const Measurement b =
      parse_measurement_csv("displacement,force\n0,0\n1e-5,1\n2e-5,2\n3e-5,3\n4e-5,4\n", kFile);
  EXPECT_DOUBLE_EQ(b.displacement[4], 4e-5);
  EXPECT_DOUBLE_EQ(b.force[4], 4.0);
}

TEST(MeasurementCsv, SemicolonWithDecimalComma) {
  const Measurement m = parse_measurement_csv(
      "Zeit (s);Extension (mm);Load (N)\n0;0;0\n0,1;0,5;1,25\n0,2;1;2,5\n0,3;1,5;3\n0,4;2;4\n",
      kFile);
  EXPECT_DOUBLE_EQ(m.displacement[1], 0.5e-3);
  EXPECT_DOUBLE_EQ(m.force[1], 1.25);
}

TEST(MeasurementCsv, ColumnsChosenByName) {
  const std::string text =
      "Crosshead (mm),Extensometer (mm),Cell (N)\n"
      "0,0,0\n1,0.5,1\n2,1,2\n3,1.5,3\n4,2,4\n";
  const Measurement m = parse_measurement_csv(text, kFile, {"extensometer", "Cell (N)"});
  EXPECT_DOUBLE_EQ(m.displacement[4], 2e-3);
  EXPECT_DOUBLE_EQ(m.force[4], 4.0);
  const auto e = error_of(text);  // no known name
  ASSERT_TRUE(e);
  EXPECT_EQ(e->line(), 1);
  EXPECT_THAT(e->what(), HasSubstr("test.csv:1: key 'displacement'"));
  EXPECT_THAT(e->what(), HasSubstr("--displacement-column"));
  EXPECT_THAT(e->what(), HasSubstr("'Crosshead (mm)'"));
}

TEST(MeasurementCsv, NoHeaderIsRefused) {
  const auto e = error_of("0,0,0\n1,2,3\n2,3,4\n3,4,5\n4,5,6\n5,6,7\n");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->line(), 1);
  EXPECT_EQ(e->key(), "header");
  EXPECT_THAT(e->what(), HasSubstr("test.csv:1: key 'header': expected a header row"));
}

TEST(MeasurementCsv, MissingForceColumnNamesTheHeaderLine) {
  const auto e = error_of("# exported by a machine\nTime (s),Extension (mm)\n0,0\n1,1\n");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->line(), 2);
  EXPECT_EQ(e->key(), "force");
  EXPECT_THAT(e->what(), HasSubstr("'Load (N)' or 'Force (N)'"));
}

TEST(MeasurementCsv, NonNumberNamesLineAndColumn) {
  const auto e = error_of("Time (s),Extension (mm),Load (N)\n0,0,0\n1,0.1,1\n2,0.2,abc\n");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->line(), 4);
  EXPECT_EQ(e->key(), "Load (N)");
  EXPECT_EQ(std::string(e->what()),
            "test.csv:4: key 'Load (N)': expected a finite number in column 3, got 'abc'");
}

TEST(MeasurementCsv, ShortRowAndEmptyField) {
  const auto short_row = error_of("Time (s),Extension (mm),Load (N)\n0,0,0\n1,0.1\n");
  ASSERT_TRUE(short_row);
  EXPECT_EQ(short_row->line(), 3);
  EXPECT_EQ(short_row->key(), "Load (N)");
  EXPECT_THAT(short_row->what(), HasSubstr("expected 3 fields per row"));
  const auto empty = error_of("Extension (mm),Load (N)\n0,0\n ,1\n");
  ASSERT_TRUE(empty);
  EXPECT_EQ(empty->line(), 3);
  EXPECT_THAT(empty->what(), HasSubstr("got an empty field"));
}

TEST(MeasurementCsv, TooFewRows) {
  const auto e = error_of("Extension (mm),Load (N)\n0,0\n1,1\n2,2\n");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->line(), 4);
  EXPECT_EQ(e->key(), "rows");
  EXPECT_THAT(e->what(), HasSubstr("expected at least 5 data rows after the header, got 3"));
}

TEST(MeasurementCsv, WrongUnitKind) {
  const auto e = error_of("Extension (mm),Load (mm)\n0,0\n");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->line(), 1);
  EXPECT_EQ(e->key(), "Load (mm)");
  EXPECT_THAT(e->what(), HasSubstr("expected a force unit (N, kN, mN), got 'mm'"));
}

TEST(MeasurementCsv, MissingFileNamesIt) {
  try {
    read_measurement_csv("/nonexistent/stemsim/test.csv");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/stemsim/test.csv"));
  }
}

}  // namespace
}  // namespace stemsim
