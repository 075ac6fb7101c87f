// Raw little-endian byte streams for the project's binary files and messages: the packed solver
// state (state_io.h) and the checkpoint (checkpoint.h). Values are copied as their bytes, so
// doubles (infinities and NaNs included) come back bit for bit.
#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace sph {

class ByteWriter {
public:
  template <typename T>
  void value(const T& v) {
    const char* c = reinterpret_cast<const char*>(&v);
    bytes.insert(bytes.end(), c, c + sizeof(T));
  }
  // A length (uint64) and the characters.
  void text(const std::string& s) {
    value<uint64_t>(s.size());
    bytes.insert(bytes.end(), s.begin(), s.end());
  }
  void raw(const std::vector<char>& b) { bytes.insert(bytes.end(), b.begin(), b.end()); }
  std::vector<char> bytes;
};

class ByteReader {
public:
  // `what` names the stream in error messages ("state", "checkpoint").
  ByteReader(const std::vector<char>& b, std::string what) : bytes_(b), what_(std::move(what)) {}
  template <typename T>
  T value() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::string text() {
    const size_t n = value<uint64_t>();
    need(n);
    std::string s(bytes_.data() + pos_, n);
    pos_ += n;
    return s;
  }
  std::vector<char> raw(size_t n) {
    need(n);
    std::vector<char> b(bytes_.begin() + pos_, bytes_.begin() + pos_ + n);
    pos_ += n;
    return b;
  }
  // Copies n elements of T into v.
  template <typename T>
  void array(std::vector<T>& v, size_t n) {
    need(n * sizeof(T));
    v.resize(n);
    std::memcpy(v.data(), bytes_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
  }
  bool done() const { return pos_ == bytes_.size(); }
  [[noreturn]] void fail(const std::string& msg) const { throw std::runtime_error(what_ + ": " + msg); }

private:
  void need(size_t n) const {
    if (n > bytes_.size() - pos_) fail("truncated");
  }
  const std::vector<char>& bytes_;
  std::string what_;
  size_t pos_ = 0;
};

}  // namespace sph
