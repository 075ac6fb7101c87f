#include "field_writer.h"

#include "atomic_file.h"
#include "hdf5_io.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace sph {

namespace {

namespace fs = std::filesystem;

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
      cracked(idx.size()), material(idx.size()),
      id(idx.size());
  for (size_t k = 0; k < idx.size(); ++k) {
    const size_t i = idx[k];
    ux[k] = p.x[i] - p.x0[i];
    uy[k] = p.y[i] - p.y0[i];
    speed[k] = std::sqrt(p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]);
    state[k] = p.state[i];
    cracked[k] = p.cracked[i];
    material[k] = p.material[i];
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
  f("material", material);
  f("id", id);
}

std::string snapshot_file(size_t k) { return "fields/" + snapshot_name(k) + ".h5"; }

// An HDF5 file created under a temporary name and renamed into place by commit(): until then
// the path holds what it held before (or nothing).
class WholeFile {
public:
  explicit WholeFile(std::string path) : path_(std::move(path)), tmp_(path_ + ".tmp") {
    errno = 0;
    id_ = H5Fcreate(tmp_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (id_ < 0) throw slope::OutputError(tmp_, slope::io_error_reason());
  }
  ~WholeFile() {
    if (id_ >= 0) {
      H5Fclose(id_);
      std::remove(tmp_.c_str());
    }
  }
  WholeFile(const WholeFile&) = delete;
  WholeFile& operator=(const WholeFile&) = delete;
  hid_t id() const { return id_; }
  void commit() {
    const herr_t closed = H5Fclose(id_);
    id_ = -1;
    if (closed < 0 || std::rename(tmp_.c_str(), path_.c_str()) != 0) {
      const std::string reason = slope::io_error_reason();
      std::remove(tmp_.c_str());
      throw slope::OutputError(path_, reason);
    }
  }

private:
  std::string path_, tmp_;
  hid_t id_ = -1;
};

// The `time` attribute of a snapshot file, or NaN when the file cannot be read.
double snapshot_time(const std::string& path) {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return std::nan("");
  double t = std::nan("");
  if (H5Aexists(f, "time") > 0) {
    const hid_t a = H5Aopen(f, "time", H5P_DEFAULT);
    if (a < 0 || H5Aread(a, H5T_NATIVE_DOUBLE, &t) < 0) t = std::nan("");
    if (a >= 0) H5Aclose(a);
  }
  H5Fclose(f);
  return t;
}

// Removes the snapshot files numbered `from` on, and any temporary file a killed run left.
void remove_snapshot_files(const fs::path& folder, size_t from) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return;
  const std::regex name(R"(snapshot_(\d+)\.h5(\.tmp)?)");
  for (const auto& e : fs::directory_iterator(folder, ec)) {
    std::smatch m;
    const std::string f = e.path().filename().string();
    if (std::regex_match(f, m, name) && (m[2].matched || std::stoull(m[1]) >= from)) fs::remove(e.path(), ec);
  }
}

void make_fields_folder(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw std::runtime_error("cannot write snapshots: no directory " + dir);
  fs::create_directories(fs::path(dir) / "fields", ec);
  if (ec) throw slope::OutputError(dir + "/fields", ec.message());
}

}  // namespace

FieldWriter::FieldWriter(const std::string& directory, bool with_dummies)
    : dir_(directory), with_dummies_(with_dummies) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  make_fields_folder(dir_);
  write_index();  // first: the index of an earlier run no longer names the files removed next
  write_xdmf();
  remove_snapshot_files(fs::path(dir_) / "fields", 0);
}

FieldWriter::FieldWriter(const std::string& directory, bool with_dummies, const std::vector<double>& times,
                         const std::vector<size_t>& counts, const std::vector<size_t>& dummy_counts,
                         const std::vector<std::string>& field_names, std::string* warning)
    : dir_(directory), with_dummies_(with_dummies), times_(times), counts_(counts),
      dummy_counts_(dummy_counts), field_names_(field_names) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  make_fields_folder(dir_);
  std::vector<size_t> lost;
  listed_.assign(times_.size(), 1);
  for (size_t k = 0; k < times_.size(); ++k) {
    const double t = snapshot_time(dir_ + "/" + snapshot_file(k));
    if (!(t == times_[k])) {
      listed_[k] = 0;
      lost.push_back(k);
    }
  }
  // Snapshots the killed run wrote after its checkpoint are written again by this one.
  write_index();
  write_xdmf();
  remove_snapshot_files(fs::path(dir_) / "fields", times_.size());
  if (!lost.empty() && warning) {
    std::ostringstream w;
    w << lost.size() << " of the " << times_.size() << " snapshots of the checkpoint are missing from "
      << dir_ << "/fields (";
    for (size_t i = 0; i < lost.size(); ++i) w << (i ? ", " : "") << snapshot_name(lost[i]);
    w << "); fields.h5 and fields.xdmf list the others";
    *warning = w.str();
  }
}

namespace {

// The datasets of one snapshot into the open file `file_id`.
void write_snapshot_fields(hid_t file_id, bool with_dummies, const Particles& p, double time, size_t& count,
                           size_t& dcount, std::vector<std::string>& names) {
  h5::write_attribute(file_id, "time", time);
  for_each_output_field(p, Kind::real, [&](const char* field, const std::vector<double>& v) {
    h5::write_vector(file_id, field, v);
    count = v.size();
    names.emplace_back(field);
  });
  if (with_dummies) {
    const h5::Group dummy = h5::Group::create(file_id, "dummy");
    for_each_output_field(p, Kind::dummy, [&](const char*  field, const std::vector<double>& v) {
      h5::write_vector(dummy.id(), field, v);
      dcount = v.size();
    });
  }
}

}  // namespace

void FieldWriter::write_snapshot_file(size_t k, const Particles& p, double time, size_t& count, size_t& dcount,
                                      std::vector<std::string>& names) const {
  const std::string path = dir_ + "/" + snapshot_file(k);
  WholeFile file(path);
  errno = 0;
  try {
    write_snapshot_fields(file.id(), with_dummies_, p, time, count, dcount, names);
  } catch (const slope::OutputError&) {
    throw;
  } catch (const std::runtime_error&) {  // an HDF5 write failed: the disk, or the file system
    throw slope::OutputError(path, slope::io_error_reason());
  }
  file.commit();
}

void FieldWriter::write(const Particles& p, double time) {
  size_t count = 0, dcount = 0;
  std::vector<std::string> names;
  write_snapshot_file(times_.size(), p, time, count, dcount, names);
  // HDF5 keeps freed blocks on its own free lists; hand them back, so that a long run's memory
  // does not grow with its snapshots (the endurance test bounds it).
  H5garbage_collect();
  field_names_ = names;
  times_.push_back(time);
  counts_.push_back(count);
  dummy_counts_.push_back(dcount);
  listed_.push_back(1);
  write_index();
  write_xdmf();
}

void FieldWriter::write_index() const {
  WholeFile index(dir_ + "/fields.h5");
  h5::write_string_attribute(index.id(), "format", "slope-sph-fields/2");
  for (size_t k = 0; k < times_.size(); ++k)
    if (listed_[k] && H5Lcreate_external(snapshot_file(k).c_str(), "/", index.id(), snapshot_name(k).c_str(),
                                         H5P_DEFAULT, H5P_DEFAULT) < 0)
      throw slope::OutputError(dir_ + "/fields.h5", "cannot link " + snapshot_name(k) + " (" +
                                                         slope::io_error_reason() + ")");
  index.commit();
}

void FieldWriter::write_xdmf() const {
  // Streamed to the file: the index grows with the snapshots, the memory does not.
  slope::write_file_atomically(dir_ + "/fields.xdmf", [&](std::ostream& x) {
    x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
      << "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (size_t k = 0; k < times_.size(); ++k) {
      if (!listed_[k]) continue;
      const std::string g = snapshot_name(k), file = snapshot_file(k);
      const size_t n = counts_[k];
      x << "   <Grid Name=\"" << g << "\" GridType=\"Uniform\">\n"
        << "    <Time Value=\"" << std::setprecision(10) << times_[k] << "\"/>\n"
        << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\"/>\n"
        << "    <Geometry GeometryType=\"X_Y\">\n";
      for (const char* c : {"x", "y"})
        x << "     <DataItem Dimensions=\"" << n << "\" NumberType=\"Float\" Precision=\"8\" "
          << "Format=\"HDF\">" << file << ":/" << c << "</DataItem>\n";
      x << "    </Geometry>\n";
      for (const std::string& f : field_names_) {
        if (f == "x" || f == "y") continue;
        x << "    <Attribute Name=\"" << f << "\" AttributeType=\"Scalar\" Center=\"Node\">\n"
          << "     <DataItem Dimensions=\"" << n << "\" NumberType=\"Float\" Precision=\"8\" "
          << "Format=\"HDF\">" << file << ":/" << f << "</DataItem>\n    </Attribute>\n";
      }
      x << "   </Grid>\n";
    }
    x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  });
}

void keep_hdf5_from_closing_files_at_exit() { H5dont_atexit(); }

}  // namespace sph
