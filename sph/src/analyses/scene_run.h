// Runs one scene from start to end: the geostatic stage, the failure stage, snapshots,
// progress lines and the run summary.
//
// Owns the order of a run and what it writes into the output directory:
//   fields.h5 / fields.xdmf  particle fields at the scene's output times (as they go; one file
//                            per snapshot in fields/, field_writer.h)
//   summary.json             scene, particle counts, steps, wall time, final state and, for
//                            verification scenes, the measured error figures
//   checkpoint.h5            the state to continue from (checkpoint.h), every
//                            sph.checkpoint_interval s of wall time, on SIGINT/SIGTERM and at the end
// A diverging run stops with a message; what was written stays, summary.json says "diverged".
// SIGINT or SIGTERM (while run_scene runs with an output directory): the run stops after the
// step under way, writes checkpoint.h5 and summary.json (status "interrupted", "signal": the
// number) and returns; the caller exits 128 + signal. A second signal kills at once.
// Resuming (RunOptions::resume) continues from out_dir/checkpoint.h5 and ends bit for bit
// where the uninterrupted run ends; the snapshots of the checkpoint are kept and those the killed
// run wrote after it are replaced.
#pragma once

#include "scene.h"

#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>

namespace sph {

struct RunOptions {
  std::string out_dir;        // must exist; empty: write nothing
  bool write_fields = true;
  bool quiet = false;         // no progress lines
  bool resume = false;        // continue from out_dir/checkpoint.h5
};

// A checkpoint that cannot be resumed from (missing, unreadable, another scene).
struct ResumeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Runs the scene; returns the summary (also written to out_dir/summary.json).
// summary["status"] is "completed", "diverged" or "interrupted". Throws ResumeError.
nlohmann::json run_scene(const slope::Scene& scene, const RunOptions& options);

}  // namespace sph
