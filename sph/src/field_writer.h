// Particle-field snapshots: HDF5 file plus an XDMF index that ParaView opens.
//
// Owns `fields.h5` and `fields.xdmf` in an output directory. Each snapshot is a group
// /snapshot_NNNN with attribute `time` holding one dataset per named field of the real
// particles (and, when asked, of the dummy particles: group /snapshot_NNNN/dummy). The HDF5
// file is flushed and the XDMF index rewritten (atomically, by rename) after every snapshot,
// so a run that stops keeps every snapshot already written.
#pragma once

#include "particles.h"

#include <string>
#include <vector>

namespace sph {

class FieldWriter {
public:
  FieldWriter(const std::string& directory, bool with_dummies);
  // Resuming a run (checkpoint.h): reopens directory/fields.h5 for appending, keeping the
  // snapshots the checkpoint lists (times, real and dummy counts, field names) and deleting any
  // written after it. When the file cannot be reopened it is renamed fields.h5.broken and a new
  // one started: the numbering goes on, the XDMF index then lists only the new snapshots, and
  // `warning` (when given) says so.
  FieldWriter(const std::string& directory, bool with_dummies, const std::vector<double>& times,
              const std::vector<size_t>& counts, const std::vector<size_t>& dummy_counts,
              const std::vector<std::string>& field_names, std::string* warning = nullptr);
  ~FieldWriter();
  FieldWriter(const FieldWriter&) = delete;
  FieldWriter& operator=(const FieldWriter&) = delete;

  void write(const Particles& p, double time);
  int snapshots() const { return static_cast<int>(times_.size()); }
  const std::vector<double>& times() const { return times_; }
  const std::vector<size_t>& counts() const { return counts_; }
  const std::vector<size_t>& dummy_counts() const { return dummy_counts_; }
  const std::vector<std::string>& field_names() const { return field_names_; }

private:
  void write_xdmf() const;
  std::string dir_;
  bool with_dummies_;
  long long file_ = -1;  // hid_t
  size_t first_ = 0;     // first snapshot in this file (a resumed run that had to start a new file)
  std::vector<double> times_;
  std::vector<size_t> counts_, dummy_counts_;
  std::vector<std::string> field_names_;
};

}  // namespace sph
