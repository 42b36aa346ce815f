// Results as bytes and back, exactly (doubles by their bit patterns): what MPI ranks send rank 0 and what a
// cache could hold. Little-endian 64-bit words; a Reader never trusts what it reads (truncation, impossible
// counts and classes throw std::runtime_error naming `what`).
#pragma once

#include <bit>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "analysis/response_class.hpp"

namespace whirl {

class ByteWriter {
 public:
  void u64(std::uint64_t v) {
    for (int b = 0; b < 8; ++b) bytes_.push_back(static_cast<char>((v >> (8 * b)) & 0xffU));
  }
  void i64(std::int64_t v) { u64(static_cast<std::uint64_t>(v)); }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void response(const ResponseClass& r) {
    i64(static_cast<std::int64_t>(r.kind));
    i64(r.period);
  }
  void text(const std::string& s) {
    u64(s.size());
    bytes_ += s;
  }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

class ByteReader {
 public:
  ByteReader(const std::string& bytes, const char* what, std::uint64_t max_items = 1u << 24)
      : bytes_(bytes), what_(what), max_items_(max_items) {}
  std::uint64_t u64() {
    if (bytes_.size() - at_ < 8) fail("truncated");
    std::uint64_t v = 0;
    for (int b = 0; b < 8; ++b) v |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes_[at_++])) << (8 * b);
    return v;
  }
  std::int64_t i64() { return static_cast<std::int64_t>(u64()); }
  double f64() { return std::bit_cast<double>(u64()); }
  std::uint64_t count() {
    const std::uint64_t n = u64();
    if (n > max_items_) fail("impossible count");
    return n;
  }
  ResponseClass response() {
    const std::int64_t kind = i64(), period = i64();
    if (kind < 0 || kind > static_cast<std::int64_t>(ResponseKind::unresolved) || period < 0 || period > 1000)
      fail("bad response class");
    return {static_cast<ResponseKind>(kind), static_cast<int>(period)};
  }
  std::string text() {
    const std::uint64_t n = count();
    if (bytes_.size() - at_ < n) fail("truncated");
    std::string s = bytes_.substr(at_, n);
    at_ += n;
    return s;
  }
  bool done() const { return at_ == bytes_.size(); }
  [[noreturn]] void fail(const char* why) const { throw std::runtime_error(std::string(what_) + ": " + why); }

 private:
  const std::string& bytes_;
  const char* what_;
  std::uint64_t max_items_;
  std::size_t at_ = 0;
};

}  // namespace whirl
