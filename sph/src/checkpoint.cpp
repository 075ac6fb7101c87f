#include "checkpoint.h"

#include "byte_buffer.h"
#include "state_io.h"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace sph {

namespace {

constexpr uint64_t kMagic = 0x3154504B'43485053ull;  // "SPHCKPT1"
constexpr uint32_t kVersion = 2;  // 2: the particles carry x_ref, y_ref (Verlet list)

}  // namespace

void write_checkpoint(const std::string& path, const Checkpoint& c) {
  ByteWriter o;
  o.value(kMagic);
  o.value(kVersion);
  const std::vector<char> state = pack_state(c.state);
  o.value<uint64_t>(state.size());
  o.raw(state);
  o.text(c.scene_name);
  o.value(c.dx);
  o.value<int32_t>(c.stage);
  o.value(c.next_output);
  o.value(c.next_check);
  o.value(c.dt_min);
  o.value(c.dt_max);
  o.value<int64_t>(c.particle_steps);
  o.value(c.wall_before_s);
  o.value<uint8_t>(c.has_tracker ? 1 : 0);
  o.value(c.peak_energy);
  o.value<uint64_t>(c.events.size());
  for (const auto& [name, t] : c.events) {
    o.text(name);
    o.value(t);
  }
  o.value<uint64_t>(c.snapshot_times.size());
  for (size_t k = 0; k < c.snapshot_times.size(); ++k) {
    o.value(c.snapshot_times[k]);
    o.value<uint64_t>(c.snapshot_counts.at(k));
    o.value<uint64_t>(c.snapshot_dummy_counts.at(k));
  }
  o.value<uint64_t>(c.field_names.size());
  for (const auto& f : c.field_names) o.text(f);

  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw std::runtime_error("cannot write " + tmp);
  const bool ok = std::fwrite(o.bytes.data(), 1, o.bytes.size(), f) == o.bytes.size();
  if (std::fclose(f) != 0 || !ok) throw std::runtime_error("cannot write " + tmp);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot rename " + tmp + " to " + path);
}

Checkpoint read_checkpoint(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot read " + path);
  const std::vector<char> bytes{std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
  ByteReader in(bytes, "checkpoint");
  try {
    if (in.value<uint64_t>() != kMagic) throw std::runtime_error("not a slope-sph checkpoint");
    if (in.value<uint32_t>() != kVersion) throw std::runtime_error("checkpoint version not understood");
    Checkpoint c;
    const size_t n = in.value<uint64_t>();
    c.state = unpack_state(in.raw(n));
    c.scene_name = in.text();
    c.dx = in.value<double>();
    c.stage = in.value<int32_t>();
    c.next_output = in.value<double>();
    c.next_check = in.value<double>();
    c.dt_min = in.value<double>();
    c.dt_max = in.value<double>();
    c.particle_steps = static_cast<long>(in.value<int64_t>());
    c.wall_before_s = in.value<double>();
    c.has_tracker = in.value<uint8_t>() != 0;
    c.peak_energy = in.value<double>();
    for (size_t k = 0, m = in.value<uint64_t>(); k < m; ++k) {
      std::string name = in.text();
      c.events[name] = in.value<double>();
    }
    for (size_t k = 0, m = in.value<uint64_t>(); k < m; ++k) {
      c.snapshot_times.push_back(in.value<double>());
      c.snapshot_counts.push_back(in.value<uint64_t>());
      c.snapshot_dummy_counts.push_back(in.value<uint64_t>());
    }
    for (size_t k = 0, m = in.value<uint64_t>(); k < m; ++k) c.field_names.push_back(in.text());
    if (!in.done()) throw std::runtime_error("trailing bytes");
    return c;
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

}  // namespace sph
