// Checkpoints of `slope-sph run`: everything the run loop needs to continue a killed run so
// that it ends bit for bit where an uninterrupted run ends.
//
// This module owns the byte layout of DIR/checkpoint.bin:
//   "SPHCKPT1" (u64 magic), u32 version, u64 length + the packed solver state (state_io.h:
//   particles, time, steps, last diagnostics), then the run loop's own state: scene name, dx,
//   stage (0 geostatic, 1 run), next snapshot time, next failure-check time, dt min/max,
//   particle-step counter, wall seconds spent before, the failure tracker's events and peak
//   kinetic energy, and the snapshots already in fields.h5 (time, real and dummy counts, field
//   names). Doubles are stored as raw bytes (infinities included). The packed state comes
//   first so that a reader can compare states without knowing the rest.
// Written to DIR/checkpoint.bin.tmp, then renamed: a reader never sees half a checkpoint.
#pragma once

#include "sph_solver.h"

#include <map>
#include <string>
#include <vector>

namespace sph {

struct Checkpoint {
  SphSolver::State state;
  std::string scene_name;
  double dx = 0.0;
  int stage = 0;
  double next_output = 0.0, next_check = 0.0;
  double dt_min = 0.0, dt_max = 0.0;
  long particle_steps = 0;
  double wall_before_s = 0.0;
  bool has_tracker = false;
  double peak_energy = 0.0;
  std::map<std::string, double> events;
  std::vector<double> snapshot_times;
  std::vector<size_t> snapshot_counts, snapshot_dummy_counts;
  std::vector<std::string> field_names;
};

// Writes atomically (temporary file, rename); throws std::runtime_error naming the path.
void write_checkpoint(const std::string& path, const Checkpoint& c);
// Throws std::runtime_error when the file is missing, truncated or not a checkpoint.
Checkpoint read_checkpoint(const std::string& path);

}  // namespace sph
