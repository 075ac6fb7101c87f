// The resume records of a factor-of-safety search: what a search leaves in its output folder so
// that `slope-sph fos --resume` skips the work already done, and the check that it was done
// under the same settings.
//
// Owns the folder's files and their formats: fos_runs.json (schema kRunsSchema: the finished
// SRF runs, losslessly (fos_result.h's encode_run), with the settings they were made under),
// fos_geostatic.bin (the packed geostatic state, state_io.h) and fos_state_<SRF bits>.bin (with
// warm_start, the end state of the largest stable SRF). The settings of a search's runs are
// the scene's (scene_settings: what enters a step or the geostatic stage), the criterion's and
// the resolution (run_settings); a file made under other settings is not reused, and a
// warning names the first setting that differs (first_difference). Every file is written
// atomically (atomic_file.h), so a search killed at any instant leaves whole files.
#pragma once

#include "fos_result.h"
#include "scene.h"
#include "sph_solver.h"
#include "srf_search.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace sph {

inline constexpr const char* kRunsSchema = "slope-sph-fos-runs/2";

// What a scene gives an SRF run besides its SRF: geometry, material and the SPH settings that
// enter a step or the geostatic stage (not the outputs, progress or checkpoints of `run`).
nlohmann::json scene_settings(const slope::Scene& scene);
// The settings of a search's runs: the scene's, the criterion's (less the search's own
// interpolated_search, which picks SRFs but changes no run) and the resolution; for a warm
// search also the SRF runs at a time (`warm_batch`), which set the states its runs start from
// (fos_warm_start.h), so that a resume under another batch does not mix two paths.
nlohmann::json run_settings(const slope::Scene& scene, const slope::srm::SolverInfo& info);
// The first key of `kept` that differs from `now`, as a JSON pointer ("/criterion/delta_fail").
std::string first_difference(const nlohmann::json& kept, const nlohmann::json& now);

// A file's bytes (none when it cannot be read).
std::vector<char> read_bytes(const std::string& path);
void write_bytes_atomically(const std::string& path, const std::vector<char>& bytes);

// The records of one search's output folder (an empty folder name: none, nothing read or
// written). Warnings go to stderr; they do not stop the search, which then runs what it could
// not reuse.
class FosRecords {
public:
  FosRecords(const std::string& out_dir, const slope::Scene& scene);

  const std::string& runs_path() const { return runs_path_; }
  const std::string& geostatic_path() const { return geostatic_path_; }
  // fos_state_<the SRF's bits, hex>.bin.
  std::string state_path(double srf) const;

  // Whether fos_runs.json says its geostatic state came from another stage: other scene
  // settings, or another SRF than `geostatic_srf` (a file without that record: SRF 1). A
  // warning says which.
  bool geostatic_of_other_stage(double geostatic_srf) const;
  // The geostatic state of fos_geostatic.bin if it has `particles` particles (a warning where
  // it cannot be read back); `quiet`: no line saying it was reused.
  std::optional<SphSolver::State> kept_geostatic(size_t particles, bool quiet) const;
  void write_geostatic(const SphSolver::State& state) const;

  // fos_runs.json's bytes (none without a folder or file).
  std::vector<char> runs_file() const;
  // The finished runs of `bytes` (fos_runs.json's) if made for this scene under `settings`,
  // else none (`warn`: with a warning saying why).
  std::vector<slope::srm::SrfRun> finished_runs(const std::vector<char>& bytes, const nlohmann::json& settings,
                                                bool warn) const;
  // fos_runs.json: `runs`, made under `settings`.
  void write_runs(const std::vector<slope::srm::SrfRun>& runs, const nlohmann::json& settings) const;

  // The packed end state kept for `srf` if it unpacks to `particles` particles, else none.
  std::vector<char> kept_state(double srf, size_t particles) const;
  void write_state(double srf, const std::vector<char>& bytes) const;

private:
  std::string dir_, runs_path_, geostatic_path_;
  const slope::Scene& scene_;
};

// --resume: the runs of `srfs` in `finished` (at the same SRF, bit for bit) copied into
// `results` (replayed, a line each unless `quiet`); returns the indices of the others, to run.
std::vector<size_t> replay_finished(const std::vector<double>& srfs, const std::vector<slope::srm::SrfRun>& finished,
                                    std::vector<slope::srm::SrfRun>& results, bool quiet);

}  // namespace sph
