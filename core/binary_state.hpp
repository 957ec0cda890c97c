#pragma once
// Raw binary state for checkpoints: plain values, vectors and Eigen arrays written as their bytes,
// read back exactly (a resumed run must continue bit for bit). Same machine and build only: a file
// starts with a tag and a format version, and anything short or mismatched is a StateFileError.
#include <Eigen/Core>
#include <cstdint>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace packbed {

struct StateFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class StateWriter {
 public:
  explicit StateWriter(std::ostream& out) : out_(out) {}
  template <class T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable<T>::value, "raw bytes only");
    out_.write(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void values(const std::vector<T>& v) {
    value(static_cast<std::uint64_t>(v.size()));
    if (!v.empty()) out_.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
  }
  // The first `columns` columns of a matrix (the live part of a preallocated array).
  template <class Derived>
  void columns(const Eigen::DenseBase<Derived>& m, Eigen::Index columns) {
    value(static_cast<std::uint64_t>(columns));
    for (Eigen::Index c = 0; c < columns; ++c)
      for (Eigen::Index r = 0; r < m.rows(); ++r) value(m(r, c));
  }
  void text(const std::string& s) { values(std::vector<char>(s.begin(), s.end())); }
  bool ok() const { return static_cast<bool>(out_); }

 private:
  std::ostream& out_;
};

class StateReader {
 public:
  explicit StateReader(std::istream& in) : in_(in) {}
  template <class T>
  T value() {
    static_assert(std::is_trivially_copyable<T>::value, "raw bytes only");
    T v;
    in_.read(reinterpret_cast<char*>(&v), sizeof(T));
    if (!in_) throw StateFileError("the state file ends early");
    return v;
  }
  template <class T>
  std::vector<T> values() {
    const auto n = value<std::uint64_t>();
    if (n > (std::uint64_t(1) << 40) / sizeof(T)) throw StateFileError("the state file is corrupt (a list of " + std::to_string(n) + ")");
    std::vector<T> v(n);
    if (n > 0) in_.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
    if (!in_) throw StateFileError("the state file ends early");
    return v;
  }
  // Into the first columns of `m`, which must have room; returns how many columns were read.
  template <class Derived>
  Eigen::Index columns(Eigen::DenseBase<Derived>& m) {
    const auto n = static_cast<Eigen::Index>(value<std::uint64_t>());
    if (n > m.cols()) throw StateFileError("the state file holds more spheres than the run");
    for (Eigen::Index c = 0; c < n; ++c)
      for (Eigen::Index r = 0; r < m.rows(); ++r) m(r, c) = value<typename Derived::Scalar>();
    return n;
  }
  std::string text() {
    const std::vector<char> v = values<char>();
    return std::string(v.begin(), v.end());
  }
  // Throws unless the next text is `expected` (a tag marking a section).
  void expect(const std::string& expected) {
    const std::string got = text();
    if (got != expected) throw StateFileError("the state file is not a " + expected + " (found '" + got.substr(0, 40) + "')");
  }

 private:
  std::istream& in_;
};

}  // namespace packbed
