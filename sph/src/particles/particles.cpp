#include "particles.h"


namespace sph {

namespace {
template <typename T>
void apply_order(std::vector<T>& v, const std::vector<uint32_t>& order, std::vector<T>& tmp) {
  tmp.resize(order.size());
  for (size_t i = 0; i < order.size(); ++i) tmp[i] = v[order[i]];
  v.swap(tmp);
}
}  // namespace

void Particles::resize(size_t n) {
  for_each_double_field([n](const char*, std::vector<double>& v) { v.resize(n, 0.0); });
  id.resize(n, 0);
  source.resize(n, -1);
  wall.resize(n, -1);
  kind.resize(n, Kind::real);
  state.resize(n, 0);
  cracked.resize(n, 0);
  material.resize(n, 0);
}

void Particles::reserve(size_t n) {
  for_each_double_field([n](const char*, std::vector<double>& v) { v.reserve(n); });
  id.reserve(n);
  source.reserve(n);
  wall.reserve(n);
  kind.reserve(n);
  state.reserve(n);
  cracked.reserve(n);
  material.reserve(n);
}

size_t Particles::add(Kind k, double px, double py, double m, double density) {
  const size_t i = size();
  resize(i + 1);
  x[i] = x0[i] = px;
  y[i] = y0[i] = py;
  mass[i] = m;
  rho[i] = density;
  kind[i] = k;
  id[i] = static_cast<uint32_t>(i);
  return i;
}

void Particles::permute(const std::vector<uint32_t>& order) {
  std::vector<double> tmp;
  for_each_state_field([&](const char*, std::vector<double>& v) { apply_order(v, order, tmp); });
  for_each_scratch_field([&](const char*, std::vector<double>& v) { v.resize(order.size()); });
  {
    std::vector<uint32_t> t;
    apply_order(id, order, t);
  }
  {
    std::vector<int16_t> t;
    apply_order(wall, order, t);
  }
  {
    std::vector<Kind> t;
    apply_order(kind, order, t);
  }
  {
    std::vector<uint8_t> t;
    apply_order(state, order, t);
    apply_order(cracked, order, t);
    apply_order(material, order, t);
  }
  // Ghost sources refer to old indices: map them through the inverse permutation.
  std::vector<int32_t> inverse(order.size());
  for (size_t i = 0; i < order.size(); ++i) inverse[order[i]] = static_cast<int32_t>(i);
  std::vector<int32_t> s(order.size());
  for (size_t i = 0; i < order.size(); ++i) {
    const int32_t old = source[order[i]];
    s[i] = old >= 0 ? inverse[old] : -1;
  }
  source.swap(s);
}

void Particles::remove_ghosts() {
  std::vector<uint32_t> keep;
  keep.reserve(size());
  for (size_t i = 0; i < size(); ++i)
    if (kind[i] != Kind::ghost) keep.push_back(static_cast<uint32_t>(i));
  if (keep.size() == size()) return;
  // Non-ghosts have no source, so permute() followed by truncation is exact.
  std::vector<uint32_t> order = keep;
  for (size_t i = 0; i < size(); ++i)
    if (kind[i] == Kind::ghost) order.push_back(static_cast<uint32_t>(i));
  permute(order);
  resize(keep.size());
}

}  // namespace sph
