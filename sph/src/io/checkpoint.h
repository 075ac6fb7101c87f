// Checkpoints of `slope-sph run`: everything the run loop needs to continue a killed run so
// that it ends bit for bit where an uninterrupted run ends.
//
// This module owns the layout of DIR/checkpoint.h5 (HDF5, native types, so every double comes
// back with the same bits):
//   /                 attributes format ("slope-sph-checkpoint/2"), scene, dx, stage (0
//                     geostatic, 1 run), next_output, next_check, dt_min, dt_max,
//                     particle_steps, wall_before_s (wall seconds spent before), has_tracker,
//                     peak_energy, and the run's stability record (stability_record.h):
//                     stability_contacts, _contact_steps, _max_contact_depth,
//                     _energy_started, _energy_start, _energy_scale, _max_energy_drift,
//                     _final_energy_drift, _next_energy_time (format 2; a format-1
//                     checkpoint, written before the record, is refused by --resume)
//   /solver           attributes time, steps, last_dt, last_vmax, last_amax; one dataset per
//                     particle field, by the name Particles gives it (every double and integer
//                     field: the whole solver state)
//   /failure_events  one attribute per failure-path event: its name, the time it happened
//   /snapshots        datasets time, count, dummy_count of the snapshots already in fields.h5;
//                     attribute fields (their field names, comma-separated)
// Written to DIR/checkpoint.h5.tmp, then renamed: a reader never sees half a checkpoint.
#pragma once

#include "sph_solver.h"
#include "stability_record.h"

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
  StabilityRecord stability;
  bool has_tracker = false;
  double peak_energy = 0.0;
  std::map<std::string, double> events;
  std::vector<double> snapshot_times;
  std::vector<size_t> snapshot_counts, snapshot_dummy_counts;
  std::vector<std::string> field_names;
};

// Writes atomically (temporary file, rename); throws std::runtime_error naming the path.
void write_checkpoint(const std::string& path, const Checkpoint& c);
// Throws std::runtime_error naming the path when the file is missing, unreadable, truncated or
// not a checkpoint of this format.
Checkpoint read_checkpoint(const std::string& path);

}  // namespace sph
