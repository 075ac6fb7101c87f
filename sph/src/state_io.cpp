#include "state_io.h"

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

namespace sph {

namespace {

constexpr uint64_t kMagic = 0x31455441'54534853ull;  // "SHSTATE1"

class Writer {
public:
  template <typename T>
  void value(const T& v) {
    const char* c = reinterpret_cast<const char*>(&v);
    bytes.insert(bytes.end(), c, c + sizeof(T));
  }
  template <typename T>
  void field(const char* name, const std::vector<T>& v) {
    const std::string n(name);
    value<uint32_t>(static_cast<uint32_t>(n.size()));
    bytes.insert(bytes.end(), n.begin(), n.end());
    value<uint32_t>(sizeof(T));
    const char* c = reinterpret_cast<const char*>(v.data());
    bytes.insert(bytes.end(), c, c + v.size() * sizeof(T));
  }
  std::vector<char> bytes;
};

class Reader {
public:
  explicit Reader(const std::vector<char>& b) : bytes_(b) {}
  template <typename T>
  T value() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  template <typename T>
  void field(const char* name, std::vector<T>& v, size_t n) {
    const uint32_t len = value<uint32_t>();
    need(len);
    const std::string got(bytes_.data() + pos_, len);
    pos_ += len;
    if (got != name) throw std::runtime_error("state: expected field '" + std::string(name) + "', found '" + got + "'");
    if (value<uint32_t>() != sizeof(T)) throw std::runtime_error("state: field '" + got + "' has another element size");
    need(n * sizeof(T));
    v.resize(n);
    std::memcpy(v.data(), bytes_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
  }
  bool done() const { return pos_ == bytes_.size(); }

private:
  void need(size_t n) const {
    if (pos_ + n > bytes_.size()) throw std::runtime_error("state: truncated");
  }
  const std::vector<char>& bytes_;
  size_t pos_ = 0;
};

}  // namespace

std::vector<char> pack_state(const SphSolver::State& state) {
  Writer w;
  w.value(kMagic);
  w.value(state.time);
  w.value<int64_t>(state.steps);
  w.value(state.last.dt);
  w.value(state.last.vmax);
  w.value(state.last.amax);
  Particles& p = const_cast<Particles&>(state.particles);  // the visitors are non-const; only read here
  w.value<uint64_t>(p.size());
  p.for_each_double_field([&](const char* name, const auto& v) { w.field(name, v); });
  p.for_each_integer_field([&](const char* name, const auto& v) { w.field(name, v); });
  return std::move(w.bytes);
}

SphSolver::State unpack_state(const std::vector<char>& bytes) {
  Reader r(bytes);
  if (r.value<uint64_t>() != kMagic) throw std::runtime_error("state: not a packed SPH state");
  SphSolver::State s;
  s.time = r.value<double>();
  s.steps = static_cast<long>(r.value<int64_t>());
  s.last.dt = r.value<double>();
  s.last.vmax = r.value<double>();
  s.last.amax = r.value<double>();
  const size_t n = r.value<uint64_t>();
  s.particles.for_each_double_field([&](const char* name, auto& v) { r.field(name, v, n); });
  s.particles.for_each_integer_field([&](const char* name, auto& v) { r.field(name, v, n); });
  if (!r.done()) throw std::runtime_error("state: trailing bytes");
  return s;
}

}  // namespace sph
