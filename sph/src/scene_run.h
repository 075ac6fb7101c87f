// Runs one scene from start to end: the geostatic stage, the failure stage, snapshots,
// progress lines and the run summary.
//
// Owns the order of a run and what it writes into the output directory:
//   fields.h5 / fields.xdmf  particle fields at the scene's output times (as they go)
//   summary.json             scene, particle counts, steps, wall time, final state and, for
//                            verification scenes, the measured error figures
// A diverging run stops with a message; what was written stays, summary.json says "diverged".
#pragma once

#include "scene.h"

#include <nlohmann/json.hpp>

#include <string>

namespace sph {

struct RunOptions {
  std::string out_dir;        // must exist; empty: write nothing
  bool write_fields = true;
  bool quiet = false;         // no progress lines
};

// Runs the scene; returns the summary (also written to out_dir/summary.json).
// summary["status"] is "completed" or "diverged".
nlohmann::json run_scene(const slope::Scene& scene, const RunOptions& options);

}  // namespace sph
