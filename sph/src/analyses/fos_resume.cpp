#include "fos_resume.h"

#include "atomic_file.h"
#include "state_io.h"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <utility>

namespace sph {

nlohmann::json scene_settings(const slope::Scene& s) {
  auto vec = [](const slope::Vec2& v) { return nlohmann::json::array({v[0], v[1]}); };
  nlohmann::json polygon = nlohmann::json::array(), cracks = nlohmann::json::array(),
                 walls = nlohmann::json::array();
  for (const slope::Vec2& v : s.polygon) polygon.push_back(vec(v));
  for (const slope::Crack& c : s.cracks) cracks.push_back({vec(c.a), vec(c.b), c.width});
  for (const slope::Wall& w : s.walls)
    walls.push_back({static_cast<int>(w.type), vec(w.a), vec(w.b), w.extend_a, w.extend_b});
  auto material = [](const slope::Material& m) {
    return nlohmann::json{{"model", static_cast<int>(m.model)}, {"density", m.density},
                          {"youngs_modulus", m.youngs_modulus}, {"poisson_ratio", m.poisson_ratio},
                          {"cohesion", m.cohesion}, {"friction_angle", m.friction_angle},
                          {"dilatancy_angle", m.dilatancy_angle}, {"fit", static_cast<int>(m.fit)}};
  };
  const slope::SphSettings& p = s.sph;
  nlohmann::json out = {
          {"geometry", {{"polygon", polygon}, {"cracks", cracks}, {"walls", walls}, {"gravity", vec(s.gravity)},
                        {"plane", static_cast<int>(s.plane)}, {"feature_point", vec(s.feature_point)}}},
          {"material", material(s.material)},
          {"sph", {{"dx", p.dx}, {"h_over_dx", p.h_over_dx}, {"kernel", static_cast<int>(p.kernel)},
                   {"kernel_correction", static_cast<int>(p.kernel_correction)}, {"cfl", p.cfl},
                   {"viscosity_alpha", p.viscosity_alpha}, {"viscosity_beta", p.viscosity_beta},
                   {"wall_viscosity_alpha", p.wall_viscosity_alpha}, {"artificial_stress", p.artificial_stress},
                   {"plastic_factor", p.plastic_factor}, {"plastic_factor_strain", p.plastic_factor_strain},
                   {"boundary", static_cast<int>(p.boundary)}, {"crack_faces", static_cast<int>(p.crack_faces)},
                   {"ghost_range", p.ghost_range}, {"geostatic_time", p.geostatic_time}, {"damping", p.damping}}}};
  // A layered scene: every material and region (a one-material scene keeps the record it had).
  if (s.layered()) {
    nlohmann::json materials = nlohmann::json::array(), regions = nlohmann::json::array();
    for (const slope::Material& m : s.materials) materials.push_back(material(m));
    for (const slope::Region& r : s.regions) {
      nlohmann::json shape = nlohmann::json::array();
      for (const auto* line : {&r.polygon, &r.top, &r.bottom}) {
        nlohmann::json pts = nlohmann::json::array();
        for (const slope::Vec2& v : *line) pts.push_back(vec(v));
        shape.push_back(pts);
      }
      regions.push_back({r.material, shape});
    }
    out["materials"] = materials;
    out["regions"] = regions;
  }
  return out;
}

nlohmann::json run_settings(const slope::Scene& scene, const slope::srm::SolverInfo& info) {
  nlohmann::json criterion = info.criterion;
  criterion.erase("interpolated_search");
  nlohmann::json s = {{"scene", scene_settings(scene)}, {"criterion", criterion}, {"resolution", info.resolution}};
  if (criterion.value("warm_start", false)) s["warm_batch"] = info.batch;
  return s;
}

std::string first_difference(const nlohmann::json& kept, const nlohmann::json& now) {
  const nlohmann::json patch = nlohmann::json::diff(kept, now);
  return patch.empty() ? std::string() : patch.front().value("path", std::string("/"));
}

std::vector<char> read_bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return {};
  return std::vector<char>(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

void write_bytes_atomically(const std::string& path, const std::vector<char>& bytes) {
  slope::write_file_atomically(
      path, [&](std::ostream& f) { f.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); },
      /*binary=*/true);
}

FosRecords::FosRecords(const std::string& out_dir, const slope::Scene& scene)
    : dir_(out_dir),
      runs_path_(out_dir.empty() ? std::string() : out_dir + "/fos_runs.json"),
      geostatic_path_(out_dir.empty() ? std::string() : out_dir + "/fos_geostatic.bin"),
      scene_(scene) {}

std::string FosRecords::state_path(double srf) const {
  uint64_t bits;
  std::memcpy(&bits, &srf, sizeof bits);
  char name[64];
  std::snprintf(name, sizeof name, "/fos_state_%016llx.bin", static_cast<unsigned long long>(bits));
  return dir_ + name;
}

bool FosRecords::geostatic_of_other_stage(double geostatic_srf) const {
  if (runs_path_.empty()) return false;
  const std::vector<char> kept = read_bytes(runs_path_);
  const nlohmann::json j = nlohmann::json::parse(kept.begin(), kept.end(), nullptr, false);
  if (kept.empty() || j.is_discarded() || !j.is_object() || !j.contains("settings") || !j["settings"].is_object())
    return false;
  const nlohmann::json& settings = j["settings"];
  if (settings.contains("scene") && settings["scene"] != scene_settings(scene_)) {
    const std::string differing = "/scene" + first_difference(settings["scene"], scene_settings(scene_));
    std::fprintf(stderr, "slope-sph: warning: %s: made with other scene settings (%s); running the geostatic stage\n",
                 runs_path_.c_str(), differing.c_str());
    return true;
  }
  const nlohmann::json c = settings.value("criterion", nlohmann::json::object());
  const double kept_srf =
      c.is_object() && c.contains("geostatic_srf") && c["geostatic_srf"].is_number() ? c["geostatic_srf"].get<double>() : 1.0;
  if (kept_srf == geostatic_srf) return false;
  std::fprintf(stderr, "slope-sph: warning: %s: its geostatic stage ran at SRF %g, not %g; running it again\n",
               runs_path_.c_str(), kept_srf, geostatic_srf);
  return true;
}

std::optional<SphSolver::State> FosRecords::kept_geostatic(size_t particles, bool quiet) const {
  if (geostatic_path_.empty()) return std::nullopt;
  const std::vector<char> bytes = read_bytes(geostatic_path_);
  if (bytes.empty()) return std::nullopt;
  try {
    SphSolver::State s = unpack_state(bytes);
    if (s.particles.size() != particles) return std::nullopt;
    if (!quiet) std::printf("[fos] resume: geostatic state from %s\n", geostatic_path_.c_str());
    return s;
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "slope-sph: warning: %s: %s; running the geostatic stage\n", geostatic_path_.c_str(),
                 e.what());
  }
  return std::nullopt;
}

void FosRecords::write_geostatic(const SphSolver::State& state) const {
  if (!geostatic_path_.empty()) write_bytes_atomically(geostatic_path_, pack_state(state));
}

std::vector<char> FosRecords::runs_file() const {
  return runs_path_.empty() ? std::vector<char>() : read_bytes(runs_path_);
}

std::vector<slope::srm::SrfRun> FosRecords::finished_runs(const std::vector<char>& bytes,
                                                          const nlohmann::json& settings, bool warn) const {
  std::vector<slope::srm::SrfRun> finished;
  if (bytes.empty()) return finished;
  try {
    const nlohmann::json j = nlohmann::json::parse(bytes.begin(), bytes.end());
    if (j.at("schema") != kRunsSchema || j.at("scene") != scene_.name)
      throw std::runtime_error("another schema or scene");
    if (j.at("settings") != settings)
      throw std::runtime_error("made with other settings (" + first_difference(j.at("settings"), settings) + ")");
    for (const auto& r : j.at("runs")) finished.push_back(slope::srm::decode_run(r));
  } catch (const std::exception& e) {
    finished.clear();
    if (warn) std::fprintf(stderr, "slope-sph: warning: %s: %s; running every SRF\n", runs_path_.c_str(), e.what());
  }
  return finished;
}

void FosRecords::write_runs(const std::vector<slope::srm::SrfRun>& runs, const nlohmann::json& settings) const {
  nlohmann::json j = {
      {"schema", kRunsSchema}, {"scene", scene_.name}, {"settings", settings}, {"runs", nlohmann::json::array()}};
  for (const auto& r : runs) j["runs"].push_back(slope::srm::encode_run(r));
  slope::srm::write_json_atomically(runs_path_, j);
}

std::vector<char> FosRecords::kept_state(double srf, size_t particles) const {
  if (dir_.empty()) return {};
  std::vector<char> bytes = read_bytes(state_path(srf));
  if (bytes.empty()) return bytes;
  try {
    if (unpack_state(bytes).particles.size() != particles) bytes.clear();
  } catch (const std::runtime_error&) {
    bytes.clear();
  }
  return bytes;
}

void FosRecords::write_state(double srf, const std::vector<char>& bytes) const {
  if (!dir_.empty()) write_bytes_atomically(state_path(srf), bytes);
}

namespace {

// The run of `finished` at exactly `srf` (bit for bit), or null.
const slope::srm::SrfRun* find_finished(const std::vector<slope::srm::SrfRun>& finished, double srf) {
  for (const auto& r : finished)
    if (std::memcmp(&r.srf, &srf, sizeof(double)) == 0) return &r;
  return nullptr;
}

}  // namespace

std::vector<size_t> replay_finished(const std::vector<double>& srfs, const std::vector<slope::srm::SrfRun>& finished,
                                    std::vector<slope::srm::SrfRun>& results, bool quiet) {
  std::vector<size_t> todo;
  for (size_t k = 0; k < srfs.size(); ++k) {
    if (const slope::srm::SrfRun* r = find_finished(finished, srfs[k])) {
      results[k] = *r;
      if (!quiet) std::printf("[fos] SRF %.4f: finished before, replayed\n", srfs[k]);
    } else {
      todo.push_back(k);
    }
  }
  return todo;
}

}  // namespace sph
