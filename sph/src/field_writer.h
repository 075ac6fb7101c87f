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
  ~FieldWriter();
  FieldWriter(const FieldWriter&) = delete;
  FieldWriter& operator=(const FieldWriter&) = delete;

  void write(const Particles& p, double time);
  int snapshots() const { return static_cast<int>(times_.size()); }
  const std::vector<double>& times() const { return times_; }

private:
  void write_xdmf() const;
  std::string dir_;
  bool with_dummies_;
  long long file_ = -1;  // hid_t
  std::vector<double> times_;
  std::vector<size_t> counts_, dummy_counts_;
  std::vector<std::string> field_names_;
};

}  // namespace sph
