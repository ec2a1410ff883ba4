// A byte encoding for results sent between MPI ranks: fixed-width little-endian integers and the
// bit patterns of doubles (NaN included), so a value arrives exactly as it was computed.
#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace pedroute {

class WireWriter {
 public:
  void u64(std::uint64_t v) {
    for (int b = 0; b < 8; ++b) bytes_.push_back(static_cast<char>((v >> (8 * b)) & 0xffu));
  }
  void i64(std::int64_t v) { u64(static_cast<std::uint64_t>(v)); }
  void f64(double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    u64(bits);
  }
  void f64s(const std::vector<double>& v) {
    u64(v.size());
    for (double x : v) f64(x);
  }
  void i64s(const std::vector<int>& v) {
    u64(v.size());
    for (int x : v) i64(x);
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

class WireReader {
 public:
  explicit WireReader(const std::string& bytes) : bytes_(bytes) {}
  std::uint64_t u64() {
    if (at_ + 8 > bytes_.size()) throw std::runtime_error("distributed: truncated message from another rank");
    std::uint64_t v = 0;
    for (int b = 0; b < 8; ++b) v |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes_[at_ + b])) << (8 * b);
    at_ += 8;
    return v;
  }
  std::int64_t i64() { return static_cast<std::int64_t>(u64()); }
  double f64() {
    const std::uint64_t bits = u64();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  std::vector<double> f64s() {
    std::vector<double> v(u64());
    for (double& x : v) x = f64();
    return v;
  }
  std::vector<int> i64s() {
    std::vector<int> v(u64());
    for (int& x : v) x = static_cast<int>(i64());
    return v;
  }
  void expect_end() const {
    if (at_ != bytes_.size()) throw std::runtime_error("distributed: unexpected bytes in a message from another rank");
  }

 private:
  const std::string& bytes_;
  std::size_t at_ = 0;
};

}  // namespace pedroute
