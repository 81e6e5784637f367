#pragma once
// One measured compression test as a testing machine records it, in SI units and in the
// order of recording.
#include <cstddef>
#include <string>
#include <vector>

namespace stemsim {

struct Measurement {
  std::string file;                 // where it was read from (for messages)
  std::string displacement_column;  // header text of the columns used
  std::string force_column;
  std::vector<double> time;          // s; empty when the file has no time column
  std::vector<double> displacement;  // m: plate gap reduction (or stem overlap), growing = load
  std::vector<double> force;         // N: compressive force, > 0 when pressed
  std::vector<int> line;             // 1-based line of each row in `file`

  std::size_t size() const { return displacement.size(); }
};

}  // namespace stemsim
