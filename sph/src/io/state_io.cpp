#include "state_io.h"

#include "byte_buffer.h"

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

namespace sph {

namespace {

constexpr uint64_t kMagic = 0x31455441'54534853ull;  // "SHSTATE1"

// A field: its name (uint32 length, characters), element size (uint32) and raw elements.
template <typename T>
void write_field(ByteWriter& w, const char* name, const std::vector<T>& v) {
  const std::string n(name);
  w.value<uint32_t>(static_cast<uint32_t>(n.size()));
  w.raw(std::vector<char>(n.begin(), n.end()));
  w.value<uint32_t>(sizeof(T));
  const char* c = reinterpret_cast<const char*>(v.data());
  w.raw(std::vector<char>(c, c + v.size() * sizeof(T)));
}

template <typename T>
void read_field(ByteReader& r, const char* name, std::vector<T>& v, size_t n) {
  const std::vector<char> got_bytes = r.raw(r.value<uint32_t>());
  const std::string got(got_bytes.begin(), got_bytes.end());
  if (got != name) r.fail("expected field '" + std::string(name) + "', found '" + got + "'");
  if (r.value<uint32_t>() != sizeof(T)) r.fail("field '" + got + "' has another element size");
  r.array(v, n);
}

}  // namespace

std::vector<char> pack_state(const SphSolver::State& state) {
  ByteWriter w;
  w.value(kMagic);
  w.value(state.time);
  w.value<int64_t>(state.steps);
  w.value(state.last.dt);
  w.value(state.last.vmax);
  w.value(state.last.amax);
  Particles& p = const_cast<Particles&>(state.particles);  // the visitors are non-const; only read here
  w.value<uint64_t>(p.size());
  p.for_each_double_field([&](const char* name, const auto& v) { write_field(w, name, v); });
  p.for_each_integer_field([&](const char* name, const auto& v) { write_field(w, name, v); });
  return std::move(w.bytes);
}

SphSolver::State unpack_state(const std::vector<char>& bytes) {
  ByteReader r(bytes, "state");
  if (r.value<uint64_t>() != kMagic) r.fail("not a packed SPH state");
  SphSolver::State s;
  s.time = r.value<double>();
  s.steps = static_cast<long>(r.value<int64_t>());
  s.last.dt = r.value<double>();
  s.last.vmax = r.value<double>();
  s.last.amax = r.value<double>();
  const size_t n = r.value<uint64_t>();
  s.particles.for_each_double_field([&](const char* name, auto& v) { read_field(r, name, v, n); });
  s.particles.for_each_integer_field([&](const char* name, auto& v) { read_field(r, name, v, n); });
  if (!r.done()) r.fail("trailing bytes");
  return s;
}

}  // namespace sph
