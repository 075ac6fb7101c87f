#include "failure_path.h"

#include <algorithm>
#include <cmath>

namespace sph {

FailureTracker::FailureTracker(const slope::Scene& scene, double dx, double eps_threshold)
    : scene_(scene), dx_(dx), eps_(eps_threshold) {
  const slope::BoundingBox box = slope::bounding_box(scene.polygon);
  xmin_ = box.xmin;
  ymin_ = box.ymin;
  ymax_ = box.ymax;
  const double xmax = box.xmax;
  ni_ = static_cast<int>(std::round((xmax - xmin_) / dx)) + 1;
  nj_ = static_cast<int>(std::round((ymax_ - ymin_) / dx)) + 1;
  // The toe: a base-level vertex where a non-horizontal edge (the face) starts or ends.
  const size_t n = scene.polygon.size();
  for (size_t i = 0; i < n; ++i) {
    const auto& v = scene.polygon[i];
    const auto& prev = scene.polygon[(i + n - 1) % n];
    const auto& next = scene.polygon[(i + 1) % n];
    if (std::abs(v[1] - ymin_) < 1e-9 && (std::abs(prev[1] - v[1]) > 1e-9 || std::abs(next[1] - v[1]) > 1e-9) &&
        v[0] > xmin_ + 1e-9) {
      features_.push_back({"toe", {v[0], v[1]}, {v[0], v[1]}});
      break;
    }
  }
  for (size_t c = 0; c < scene.cracks.size(); ++c) {
    const slope::Crack& k = scene.cracks[c];
    features_.push_back({"crack " + std::to_string(c + 1), k.a, k.b});
    // The buried tip: the end farther from the top surface.
    const auto& tip = k.a[1] < k.b[1] ? k.a : k.b;
    features_.push_back({"crack " + std::to_string(c + 1) + " tip", tip, tip});
  }
}

std::vector<Band> FailureTracker::bands(const Particles& p) const {
  // Lattice map of the plastic particles by reference position.
  std::vector<long> grid(static_cast<size_t>(ni_) * nj_, -1);
  auto cell = [&](size_t i, int& ci, int& cj) {
    ci = static_cast<int>(std::floor((p.x0[i] - xmin_) / dx_));
    cj = static_cast<int>(std::floor((p.y0[i] - ymin_) / dx_));
    return ci >= 0 && ci < ni_ && cj >= 0 && cj < nj_;
  };
  for (size_t i = 0; i < p.size(); ++i) {
    int ci, cj;
    if (p.kind[i] == Kind::real && p.eps_p[i] >= eps_ && cell(i, ci, cj))
      grid[static_cast<size_t>(cj) * ni_ + ci] = static_cast<long>(i);
  }
  std::vector<Band> out;
  std::vector<char> seen(grid.size(), 0);
  for (size_t g = 0; g < grid.size(); ++g) {
    if (grid[g] < 0 || seen[g]) continue;
    Band band;
    std::vector<size_t> stack{g};
    seen[g] = 1;
    while (!stack.empty()) {
      const size_t c = stack.back();
      stack.pop_back();
      band.members.push_back(static_cast<size_t>(grid[c]));
      const int ci = static_cast<int>(c % ni_), cj = static_cast<int>(c / ni_);
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int a = ci + di, b = cj + dj;
          if (a < 0 || a >= ni_ || b < 0 || b >= nj_) continue;
          const size_t k = static_cast<size_t>(b) * ni_ + a;
          if (grid[k] >= 0 && !seen[k]) {
            seen[k] = 1;
            stack.push_back(k);
          }
        }
    }
    for (const Feature& f : features_)
      if (touches(p, band.members, f)) band.touches.push_back(f.name);
    if (std::any_of(band.members.begin(), band.members.end(),
                    [&](size_t i) { return p.y0[i] >= ymax_ - 1.5 * dx_; }))
      band.touches.push_back("top surface");
    // Centreline: bins along the band's principal axis (reference positions), mean current
    // position per bin.
    double mx = 0, my = 0;
    for (size_t i : band.members) {
      mx += p.x0[i];
      my += p.y0[i];
    }
    const double nm = static_cast<double>(band.members.size());
    mx /= nm;
    my /= nm;
    double sxx = 0, syy = 0, sxy = 0;
    for (size_t i : band.members) {
      sxx += (p.x0[i] - mx) * (p.x0[i] - mx);
      syy += (p.y0[i] - my) * (p.y0[i] - my);
      sxy += (p.x0[i] - mx) * (p.y0[i] - my);
    }
    const double theta = 0.5 * std::atan2(2 * sxy, sxx - syy);
    const double ux = std::cos(theta), uy = std::sin(theta);
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i : band.members) {
      const double s = (p.x0[i] - mx) * ux + (p.y0[i] - my) * uy;
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
    const int bins = std::max(1, std::min(40, static_cast<int>((hi - lo) / (2 * dx_))));
    std::vector<double> bx(bins, 0), by(bins, 0), bx0(bins, 0), by0(bins, 0), bn(bins, 0);
    for (size_t i : band.members) {
      const double s = (p.x0[i] - mx) * ux + (p.y0[i] - my) * uy;
      const int b = std::min(bins - 1, static_cast<int>((s - lo) / (hi - lo + 1e-12) * bins));
      bx[b] += p.x[i];
      by[b] += p.y[i];
      bx0[b] += p.x0[i];
      by0[b] += p.y0[i];
      bn[b] += 1;
    }
    for (int b = 0; b < bins; ++b)
      if (bn[b] > 0) {
        band.centreline.push_back({bx[b] / bn[b], by[b] / bn[b]});
        band.initial_centreline.push_back({bx0[b] / bn[b], by0[b] / bn[b]});
      }
    out.push_back(std::move(band));
  }
  std::sort(out.begin(), out.end(),
            [](const Band& a, const Band& b) { return a.members.size() > b.members.size(); });
  return out;
}

bool FailureTracker::touches(const Particles& p, const std::vector<size_t>& members,
                             const Feature& f) const {
  for (size_t i : members)
    if (slope::distance_to_segment({p.x0[i], p.y0[i]}, f.a, f.b) <= 1.5 * dx_) return true;
  return false;
}

void FailureTracker::check(const Particles& p, double t, size_t feature, double kinetic_energy) {
  peak_energy_ = std::max(peak_energy_, kinetic_energy);
  auto mark = [&](const std::string& name) { events_.emplace(name, t); };
  const size_t ncrack = scene_.cracks.size();
  for (const Band& b : bands(p)) {
    auto has = [&](const std::string& f) {
      return std::find(b.touches.begin(), b.touches.end(), f) != b.touches.end();
    };
    if (ncrack >= 1 && has("crack 1 tip") && has("toe")) mark("band_links_crack_tip_and_toe");
    for (size_t c = 1; c < ncrack; ++c)
      if (has("crack " + std::to_string(c)) && has("crack " + std::to_string(c + 1)))
        mark("crack_" + std::to_string(c) + "_links_crack_" + std::to_string(c + 1));
    if (ncrack >= 2 && has("crack " + std::to_string(ncrack)) && has("top surface"))
      mark("crack_" + std::to_string(ncrack) + "_reaches_top_surface");
    bool reaches_top = has("top surface");
    // A crack open at the top surface carries the band on to it.
    for (size_t c = 0; c < ncrack; ++c)
      if (has("crack " + std::to_string(c + 1)) &&
          std::max(scene_.cracks[c].a[1], scene_.cracks[c].b[1]) >= ymax_ - 1e-9)
        reaches_top = true;
    if (has("toe") && reaches_top) mark("band_links_toe_and_top");
  }
  if (events_.count("band_links_toe_and_top") &&
      std::hypot(p.x[feature] - p.x0[feature], p.y[feature] - p.y0[feature]) > 2.0 * dx_)
    mark("block_separates");
  if (events_.count("block_separates") && t > events_.at("block_separates") &&
      kinetic_energy < 0.01 * peak_energy_)
    mark("motion_stops");
}

nlohmann::json FailureTracker::report(const Particles& p) const {
  nlohmann::json j;
  j["eps_p_threshold"] = eps_;
  j["motion_stops_energy_fraction"] = 0.01;
  j["peak_kinetic_energy"] = peak_energy_;
  j["events"] = nlohmann::json::object();
  for (const auto& [k, v] : events_) j["events"][k] = v;
  const std::vector<Band> b = bands(p);
  j["bands"] = nlohmann::json::array();
  for (size_t k = 0; k < std::min<size_t>(3, b.size()); ++k)
    j["bands"].push_back({{"particles", b[k].members.size()},
                          {"touches", b[k].touches},
                          {"centreline", b[k].centreline}});
  return j;
}

}  // namespace sph
