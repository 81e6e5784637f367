#pragma once
// Raw little-endian records for checkpoints: numbers are copied byte for byte (doubles
// round-trip bit-exactly), vectors carry their length, and a reader that runs past the end
// or meets a wrong section tag throws CheckpointFormatError.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <Eigen/Geometry>

#include "core/vec.hpp"

namespace stemsim {

struct CheckpointFormatError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class BinaryWriter {
 public:
  template <typename T>
    requires std::is_arithmetic_v<T>
  void put(T v) {
    const auto* p = reinterpret_cast<const char*>(&v);
    bytes_.append(p, sizeof(T));
  }
  void put(const std::string& s) {
    put<std::uint64_t>(s.size());
    bytes_.append(s);
  }
  void put(const Vec3& v) {
    for (int i = 0; i < 3; ++i) put(v[i]);
  }
  void put(const Quat& q) {
    for (const double c : {q.w(), q.x(), q.y(), q.z()}) put(c);
  }
  void put(const Eigen::Isometry3d& t) {
    for (int i = 0; i < 16; ++i) put(t.matrix().data()[i]);
  }
  template <typename T>
  void put(const std::vector<T>& v) {
    put<std::uint64_t>(v.size());
    if constexpr (std::is_arithmetic_v<T>) {
      if (!v.empty()) bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
    } else {
      for (const T& x : v) put(x);
    }
  }
  /// A four-letter section tag: a reader checks it to find a file cut or misread early.
  void tag(std::string_view four) { bytes_.append(four.substr(0, 4)); }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

class BinaryReader {
 public:
  explicit BinaryReader(std::string_view bytes) : bytes_(bytes) {}

  template <typename T>
    requires std::is_arithmetic_v<T>
  T get() {
    T v;
    std::memcpy(&v, take(sizeof(T)), sizeof(T));
    return v;
  }
  void get(double& v) { v = get<double>(); }
  void get(std::string& s) {
    const auto n = length(1);
    s.assign(take(n), n);
  }
  void get(Vec3& v) {
    for (int i = 0; i < 3; ++i) v[i] = get<double>();
  }
  void get(Quat& q) {
    const double w = get<double>(), x = get<double>(), y = get<double>(), z = get<double>();
    q = Quat(w, x, y, z);
  }
  void get(Eigen::Isometry3d& t) {
    for (int i = 0; i < 16; ++i) t.matrix().data()[i] = get<double>();
  }
  template <typename T>
  void get(std::vector<T>& v) {
    if constexpr (std::is_arithmetic_v<T>) {
      const auto n = length(sizeof(T));
      v.resize(n);
      const char* from = take(n * sizeof(T));
      if (n > 0) std::memcpy(v.data(), from, n * sizeof(T));  // an empty vector's data() may be null
    } else {
      const auto n = length(1);
      v.resize(n);
      for (T& x : v) get(x);
    }
  }
  void tag(std::string_view four) {
    const std::string_view got(take(4), 4);
    if (got != four.substr(0, 4))
      throw CheckpointFormatError("section '" + std::string(four) + "' expected, found '" +
                                  std::string(got) + "'");
  }
  bool at_end() const { return at_ == bytes_.size(); }

 private:
  const char* take(std::size_t n) {
    if (n > bytes_.size() - at_) throw CheckpointFormatError("the file ends early (truncated)");
    const char* p = bytes_.data() + at_;
    at_ += n;
    return p;
  }
  /// A vector or string length, checked against what is left (a corrupt length fails here).
  std::size_t length(std::size_t min_item_bytes) {
    const auto n = get<std::uint64_t>();
    if (n > (bytes_.size() - at_) / min_item_bytes)
      throw CheckpointFormatError("a length past the end of the file (corrupt or truncated)");
    return static_cast<std::size_t>(n);
  }
  std::string_view bytes_;
  std::size_t at_ = 0;
};

}  // namespace stemsim
