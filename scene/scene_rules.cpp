#include "scene_rules.h"

#include <unistd.h>

#include <filesystem>

namespace slope {

namespace {

namespace fs = std::filesystem;

// Throws unless `p` is an existing directory this process may create files in.
void require_writable_directory(const std::string& what, const fs::path& p) {
  std::error_code ec;
  if (!fs::is_directory(p, ec))
    throw SceneError(what, "--out", (p.string() == what ? std::string("exists and is not a directory")
                                                        : p.string() + " is not a directory"));
  if (::access(p.c_str(), W_OK | X_OK) != 0)
    throw SceneError(what, "--out", (p.string() == what ? std::string("directory") : p.string()) + " is not writable");
}

}  // namespace

void prepare_output_directory(const std::string& dir) {
  if (dir.empty()) throw SceneError("<empty path>", "--out", "the output directory is empty");
  std::error_code ec;
  fs::path p(dir);
  if (fs::exists(p, ec)) {
    require_writable_directory(dir, p);
    return;
  }
  fs::path parent = fs::absolute(p, ec).parent_path();
  while (!parent.empty() && !fs::exists(parent, ec) && parent != parent.root_path()) parent = parent.parent_path();
  require_writable_directory(dir, parent);
  fs::create_directories(p, ec);
  if (ec) throw SceneError(dir, "--out", "cannot create output directory: " + ec.message());
}

void check_output_file(const std::string& path) {
  if (path.empty()) throw SceneError("<empty path>", "--out", "the output file is empty");
  std::error_code ec;
  const fs::path p(path);
  if (fs::is_directory(p, ec)) throw SceneError(path, "--out", "is a directory, not a file");
  fs::path parent = fs::absolute(p, ec).parent_path();
  if (!fs::is_directory(parent, ec))
    throw SceneError(path, "--out", "folder " + parent.string() +
                                        (fs::exists(parent, ec) ? " is not a directory" : " does not exist"));
  if (::access(parent.c_str(), W_OK | X_OK) != 0)
    throw SceneError(path, "--out", "folder " + parent.string() + " is not writable");
  if (fs::exists(p, ec) && ::access(p.c_str(), W_OK) != 0) throw SceneError(path, "--out", "is not writable");
}

void check_strength_reduction_scene(const Scene& scene, Solver solver) {
  if (!scene.has_feature_point)
    throw SceneError(scene.file, "geometry.feature_point",
                     "missing (a factor of safety judges stability by the feature point's displacement)");
  bool plastic = false;
  for (const Material& m : scene.materials) plastic = plastic || m.model == MaterialModel::drucker_prager;
  if (!plastic)
    throw SceneError(scene.file, scene.layered() ? "material" : "material.model",
                     scene.layered() ? "no [[material]] is \"drucker_prager\": a factor of safety needs one (an "
                                       "elastic slope never fails)"
                                     : "must be \"drucker_prager\" for a factor of safety (an elastic slope never fails)");
  if (solver == Solver::sph && !(scene.sph.geostatic_time > 0))
    throw SceneError(scene.file, "sph.geostatic_time",
                     "must be > 0 for a factor of safety (every SRF run starts from the geostatic equilibrium)");
}

}  // namespace slope
