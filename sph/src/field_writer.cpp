#include "field_writer.h"

#include "hdf5_io.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace sph {

namespace {

std::string snapshot_name(size_t k) {
  std::ostringstream s;
  s << "snapshot_" << std::setw(4) << std::setfill('0') << k;
  return s.str();
}

// The fields written for each particle group, by name.
template <typename F>
void for_each_output_field(const Particles& p, Kind kind, F&& f) {
  std::vector<size_t> idx;
  for (size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == kind) idx.push_back(i);
  auto gather = [&](const std::vector<double>& src) {
    std::vector<double> out(idx.size());
    for (size_t k = 0; k < idx.size(); ++k) out[k] = src[idx[k]];
    return out;
  };
  std::vector<double> ux(idx.size()), uy(idx.size()), speed(idx.size()), state(idx.size()),
      cracked(idx.size()),
      id(idx.size());
  for (size_t k = 0; k < idx.size(); ++k) {
    const size_t i = idx[k];
    ux[k] = p.x[i] - p.x0[i];
    uy[k] = p.y[i] - p.y0[i];
    speed[k] = std::sqrt(p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]);
    state[k] = p.state[i];
    cracked[k] = p.cracked[i];
    id[k] = p.id[i];
  }
  f("x", gather(p.x));
  f("y", gather(p.y));
  f("x0", gather(p.x0));
  f("y0", gather(p.y0));
  f("ux", ux);
  f("uy", uy);
  f("vx", gather(p.vx));
  f("vy", gather(p.vy));
  f("speed", speed);
  f("rho", gather(p.rho));
  f("sigma_xx", gather(p.sxx));
  f("sigma_yy", gather(p.syy));
  f("sigma_xy", gather(p.sxy));
  f("sigma_zz", gather(p.szz));
  f("eps_p", gather(p.eps_p));
  f("state", state);
  f("cracked", cracked);
  f("id", id);
}

// File access with a bounded metadata cache: HDF5 lets it grow to 32 MiB by default, which a
// long run writing many snapshots would reach (the memory of the run then grows with its
// snapshot count); kMetadataCacheBytes caps it.
constexpr size_t kMetadataCacheBytes = 2u << 20;

struct FileAccess {
  hid_t id = H5Pcreate(H5P_FILE_ACCESS);
  FileAccess() {
    H5AC_cache_config_t config;
    config.version = H5AC__CURR_CACHE_CONFIG_VERSION;
    if (H5Pget_mdc_config(id, &config) >= 0) {
      config.set_initial_size = true;
      config.initial_size = kMetadataCacheBytes / 2;
      config.min_size = kMetadataCacheBytes / 4;
      config.max_size = kMetadataCacheBytes;
      H5Pset_mdc_config(id, &config);
    }
  }
  ~FileAccess() { H5Pclose(id); }
};

}  // namespace

FieldWriter::FieldWriter(const std::string& directory, bool with_dummies)
    : dir_(directory), with_dummies_(with_dummies) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const std::string path = dir_ + "/fields.h5";
  file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, FileAccess().id);
  if (file_ < 0) throw std::runtime_error("cannot create " + path);
}

FieldWriter::FieldWriter(const std::string& directory, bool with_dummies, const std::vector<double>& times,
                         const std::vector<size_t>& counts, const std::vector<size_t>& dummy_counts,
                         const std::vector<std::string>& field_names, std::string* warning)
    : dir_(directory), with_dummies_(with_dummies), times_(times), counts_(counts),
      dummy_counts_(dummy_counts), field_names_(field_names) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const std::string path = dir_ + "/fields.h5";
  hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, FileAccess().id);
  bool ok = f >= 0;
  for (size_t k = 0; ok && k < times_.size(); ++k)
    ok = H5Lexists(f, snapshot_name(k).c_str(), H5P_DEFAULT) > 0;
  if (ok) {
    // Snapshots the killed run wrote after its checkpoint are written again by this one.
    for (size_t k = times_.size(); H5Lexists(f, snapshot_name(k).c_str(), H5P_DEFAULT) > 0; ++k)
      H5Ldelete(f, snapshot_name(k).c_str(), H5P_DEFAULT);
    H5Fflush(f, H5F_SCOPE_GLOBAL);
    file_ = f;
    write_xdmf();
    return;
  }
  if (f >= 0) H5Fclose(f);
  const std::string broken = path + ".broken";
  std::rename(path.c_str(), broken.c_str());
  if (warning)
    *warning = "cannot reopen " + path + " with the " + std::to_string(times_.size()) +
               " snapshots of the checkpoint; kept as " + broken + ", new snapshots go to a new " + path;
  first_ = times_.size();
  file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, FileAccess().id);
  if (file_ < 0) throw std::runtime_error("cannot create " + path);
}

FieldWriter::~FieldWriter() {
  if (file_ >= 0) H5Fclose(static_cast<hid_t>(file_));
}

void FieldWriter::write(const Particles& p, double time) {
  const std::string name = snapshot_name(times_.size());
  hid_t group = H5Gcreate2(static_cast<hid_t>(file_), name.c_str(), H5P_DEFAULT, H5P_DEFAULT,
                           H5P_DEFAULT);
  if (group < 0) throw std::runtime_error("HDF5: cannot create group " + name);
  h5::write_attribute(group, "time", time);
  size_t count = 0;
  std::vector<std::string> names;
  for_each_output_field(p, Kind::real, [&](const char* field, const std::vector<double>& v) {
    h5::write_vector(group, field, v);
    count = v.size();
    names.emplace_back(field);
  });
  size_t dcount = 0;
  if (with_dummies_) {
    hid_t dg = H5Gcreate2(group, "dummy", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    for_each_output_field(p, Kind::dummy, [&](const char* field, const std::vector<double>& v) {
      h5::write_vector(dg, field, v);
      dcount = v.size();
    });
    H5Gclose(dg);
  }
  H5Gclose(group);
  H5Fflush(static_cast<hid_t>(file_), H5F_SCOPE_GLOBAL);
  // HDF5 keeps freed blocks on its own free lists; hand them back, so that a long run's memory
  // does not grow with its snapshots (the endurance test bounds it).
  H5garbage_collect();
  field_names_ = names;
  times_.push_back(time);
  counts_.push_back(count);
  dummy_counts_.push_back(dcount);
  write_xdmf();
}

void FieldWriter::write_xdmf() const {
  // Streamed to the file: the index grows with the snapshots, the memory does not.
  const std::string path = dir_ + "/fields.xdmf", tmp = path + ".tmp";
  std::ofstream x(tmp);
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
    << "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (size_t k = first_; k < times_.size(); ++k) {
    const std::string g = snapshot_name(k);
    const size_t n = counts_[k];
    x << "   <Grid Name=\"" << g << "\" GridType=\"Uniform\">\n"
      << "    <Time Value=\"" << std::setprecision(10) << times_[k] << "\"/>\n"
      << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\"/>\n"
      << "    <Geometry GeometryType=\"X_Y\">\n";
    for (const char* c : {"x", "y"})
      x << "     <DataItem Dimensions=\"" << n << "\" NumberType=\"Float\" Precision=\"8\" "
        << "Format=\"HDF\">fields.h5:/" << g << "/" << c << "</DataItem>\n";
    x << "    </Geometry>\n";
    for (const std::string& f : field_names_) {
      if (f == "x" || f == "y") continue;
      x << "    <Attribute Name=\"" << f << "\" AttributeType=\"Scalar\" Center=\"Node\">\n"
        << "     <DataItem Dimensions=\"" << n << "\" NumberType=\"Float\" Precision=\"8\" "
        << "Format=\"HDF\">fields.h5:/" << g << "/" << f << "</DataItem>\n    </Attribute>\n";
    }
    x << "   </Grid>\n";
  }
  x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  x.close();
  if (!x) throw std::runtime_error("cannot write " + tmp);
  std::rename(tmp.c_str(), path.c_str());
}

}  // namespace sph
