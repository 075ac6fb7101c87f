// Particle-field snapshots: one HDF5 file per snapshot, an HDF5 index and an XDMF index.
//
// Owns, in an output directory:
//   fields/snapshot_NNNN.h5  one snapshot: root attribute `time`, one dataset per named field
//                            of the real particles and, when asked, group `dummy` with the same
//                            fields of the dummy particles;
//   fields.h5                the index: a link /snapshot_NNNN to the root of each snapshot file
//                            (HDF5 external links, resolved next to fields.h5), so h5py,
//                            h5dump and ParaView read it as one file of groups;
//   fields.xdmf              the XDMF index ParaView opens, naming the snapshot files.
// Every file is written whole under a temporary name and renamed into place, so a run killed
// at any instant leaves the snapshots written before the kill, an index that lists exactly
// those and nothing half-written (ctest kill_during_output kills a run at its crash points).
#pragma once

#include "particles.h"

#include <string>
#include <vector>

namespace sph {

class FieldWriter {
public:
  // A new run: snapshot files of an earlier run in the directory are removed and empty
  // indexes written. Throws std::runtime_error when the directory cannot be written.
  FieldWriter(const std::string& directory, bool with_dummies);
  // Resuming a run (checkpoint.h): keeps the snapshots the checkpoint lists (times, real and
  // dummy counts, field names), removes any written after it, and rewrites both indexes. A
  // snapshot of the checkpoint whose file is missing or holds another time is left out of the
  // indexes (the numbering goes on) and `warning` (when given) names it.
  FieldWriter(const std::string& directory, bool with_dummies, const std::vector<double>& times,
              const std::vector<size_t>& counts, const std::vector<size_t>& dummy_counts,
              const std::vector<std::string>& field_names, std::string* warning = nullptr);
  FieldWriter(const FieldWriter&) = delete;
  FieldWriter& operator=(const FieldWriter&) = delete;

  void write(const Particles& p, double time);
  int snapshots() const { return static_cast<int>(times_.size()); }
  const std::vector<double>& times() const { return times_; }
  const std::vector<size_t>& counts() const { return counts_; }
  const std::vector<size_t>& dummy_counts() const { return dummy_counts_; }
  const std::vector<std::string>& field_names() const { return field_names_; }

private:
  // Writes snapshot k whole or not at all; a failed write throws slope::OutputError.
  void write_snapshot_file(size_t k, const Particles& p, double time, size_t& count, size_t& dcount,
                           std::vector<std::string>& names) const;
  void write_index() const;
  void write_xdmf() const;
  std::string dir_;
  bool with_dummies_;
  std::vector<double> times_;
  std::vector<size_t> counts_, dummy_counts_;
  std::vector<char> listed_;  // snapshot k is in the indexes (its file is there)
  std::vector<std::string> field_names_;
};

// To be called first thing in main, before any HDF5 call. A file whose close failed (a full
// disk) stays open inside HDF5, and HDF5's own clean-up at exit would close it again and crash;
// every file of this program is closed where it is written, so that clean-up has nothing else
// to do and is switched off.
void keep_hdf5_from_closing_files_at_exit();

}  // namespace sph
