// Particle-field snapshots (field_writer.h): two snapshots of a small mixed particle set are
// read back from fields.h5 with the HDF5 C API and compared bit for bit with the fields of the
// real particles (and of the dummies in their own group); the XDMF index, rewritten after
// every snapshot, names exactly the datasets that exist, with their sizes and the times.
#include "field_writer.h"
#include "particles.h"
#include "random_state.h"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kFields = {
    "x", "y", "x0", "y0", "ux", "uy", "vx", "vy", "speed", "rho", "sigma_xx", "sigma_yy",
    "sigma_xy", "sigma_zz", "eps_p", "state", "cracked", "material", "id"};

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() /
                     ("slope_field_writer_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// 6 real, 3 dummy and 2 ghost particles, interleaved, with random fields and a few special
// values (negative zero, a subnormal, a large value).
sph::Particles particle_set(unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  sph::Particles p;
  const sph::Kind kinds[] = {sph::Kind::real, sph::Kind::dummy, sph::Kind::real, sph::Kind::ghost,
                             sph::Kind::real, sph::Kind::real, sph::Kind::dummy, sph::Kind::real,
                             sph::Kind::ghost, sph::Kind::dummy, sph::Kind::real};
  for (sph::Kind k : kinds) {
    const size_t i = p.add(k, u(rng), u(rng), 2.96, 1850.0 * (1 + 0.01 * u(rng)));
    p.x[i] += 1e-3 * u(rng);  // displaced: ux, uy nonzero
    p.y[i] += 1e-3 * u(rng);
    sph::testing::randomise_state(p, i, rng, 1e-2);
    p.id[i] = static_cast<uint32_t>(1000 + 7 * i);
  }
  p.sxy[0] = -0.0;
  p.sxx[2] = 4.9e-320;  // subnormal
  p.syy[4] = 1.5e300;
  return p;
}

// The fields the writer promises, by name, for the particles of one kind, in storage order.
std::map<std::string, std::vector<double>> expected_fields(const sph::Particles& p, sph::Kind kind) {
  std::map<std::string, std::vector<double>> f;
  for (size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != kind) continue;
    f["x"].push_back(p.x[i]);
    f["y"].push_back(p.y[i]);
    f["x0"].push_back(p.x0[i]);
    f["y0"].push_back(p.y0[i]);
    f["ux"].push_back(p.x[i] - p.x0[i]);
    f["uy"].push_back(p.y[i] - p.y0[i]);
    f["vx"].push_back(p.vx[i]);
    f["vy"].push_back(p.vy[i]);
    f["speed"].push_back(std::sqrt(p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]));
    f["rho"].push_back(p.rho[i]);
    f["sigma_xx"].push_back(p.sxx[i]);
    f["sigma_yy"].push_back(p.syy[i]);
    f["sigma_xy"].push_back(p.sxy[i]);
    f["sigma_zz"].push_back(p.szz[i]);
    f["eps_p"].push_back(p.eps_p[i]);
    f["state"].push_back(p.state[i]);
    f["cracked"].push_back(p.cracked[i]);
    f["material"].push_back(p.material[i]);
    f["id"].push_back(p.id[i]);
  }
  return f;
}

struct H5File {
  hid_t id;
  explicit H5File(const std::string& path) : id(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT)) {}
  ~H5File() {
    if (id >= 0) H5Fclose(id);
  }
};

bool link_exists(hid_t loc, const std::string& name) { return H5Lexists(loc, name.c_str(), H5P_DEFAULT) > 0; }

// Reads a 1-D double dataset; false if it is not one.
bool read_dataset(hid_t file, const std::string& path, std::vector<double>& out) {
  if (!link_exists(file, path)) return false;
  const hid_t set = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  if (set < 0) return false;
  const hid_t space = H5Dget_space(set);
  hsize_t n = 0;
  const bool one_d = H5Sget_simple_extent_ndims(space) == 1;
  if (one_d) H5Sget_simple_extent_dims(space, &n, nullptr);
  const hid_t type = H5Dget_type(set);
  const bool is_double = H5Tequal(type, H5T_NATIVE_DOUBLE) > 0;
  out.assign(n, std::numeric_limits<double>::quiet_NaN());
  bool ok = one_d && is_double;
  if (ok && n > 0) ok = H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) >= 0;
  H5Tclose(type);
  H5Sclose(space);
  H5Dclose(set);
  return ok;
}

bool read_time(hid_t file, const std::string& group, double& t) {
  const hid_t attr = H5Aopen_by_name(file, group.c_str(), "time", H5P_DEFAULT, H5P_DEFAULT);
  if (attr < 0) return false;
  const bool ok = H5Aread(attr, H5T_NATIVE_DOUBLE, &t) >= 0;
  H5Aclose(attr);
  return ok;
}

// Number of links (datasets and groups) in a group.
hsize_t links_in(hid_t file, const std::string& group) {
  H5G_info_t info{};
  const hid_t g = H5Gopen2(file, group.c_str(), H5P_DEFAULT);
  if (g < 0) return 0;
  H5Gget_info(g, &info);
  H5Gclose(g);
  return info.nlinks;
}

bool bitwise_equal(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * 8) == 0);
}

std::string read_text(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST(FieldWriter, SnapshotsReadBackBitForBit) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // failed look-ups below are answers, not errors
  const fs::path dir = fresh_dir("bits");
  sph::Particles p = particle_set(1);
  const double t0 = 0.0, t1 = 0.1;  // 0.1 is not a short binary fraction
  std::vector<std::map<std::string, std::vector<double>>> real, dummy;
  {
    sph::FieldWriter w(dir.string(), true);
    w.write(p, t0);
    real.push_back(expected_fields(p, sph::Kind::real));
    dummy.push_back(expected_fields(p, sph::Kind::dummy));
    p = particle_set(2);
    w.write(p, t1);
    real.push_back(expected_fields(p, sph::Kind::real));
    dummy.push_back(expected_fields(p, sph::Kind::dummy));
    EXPECT_EQ(w.snapshots(), 2);
    EXPECT_EQ(w.times(), (std::vector<double>{t0, t1}));
  }
  H5File f((dir / "fields.h5").string());
  ASSERT_GE(f.id, 0) << "cannot open " << dir / "fields.h5";
  EXPECT_EQ(links_in(f.id, "/"), 2u);
  size_t compared = 0, differing = 0;
  for (size_t k = 0; k < 2; ++k) {
    const std::string g = k == 0 ? "/snapshot_0000" : "/snapshot_0001";
    double t = -1;
    ASSERT_TRUE(read_time(f.id, g, t)) << g;
    EXPECT_TRUE(bitwise_equal({t}, {k == 0 ? t0 : t1})) << g << " time " << t;
    EXPECT_EQ(links_in(f.id, g), kFields.size() + 1);  // the fields and the dummy group
    EXPECT_EQ(links_in(f.id, g + "/dummy"), kFields.size());
    for (const std::string& name : kFields)
      for (int d = 0; d < 2; ++d) {
        const std::string path = g + (d ? "/dummy/" : "/") + name;
        const std::vector<double>& want = (d ? dummy : real)[k][name];
        std::vector<double> got;
        ASSERT_TRUE(read_dataset(f.id, path, got)) << path;
        ++compared;
        if (!bitwise_equal(got, want)) {
          ++differing;
          ADD_FAILURE() << path << ": " << got.size() << " values differ from the " << want.size()
                        << " written";
        }
      }
  }
  std::printf("read back %zu datasets (2 snapshots x %zu fields x real/dummy, 6 real and 3 dummy "
              "particles of 11): %zu differ bit for bit\n", compared, kFields.size(), differing);
  EXPECT_EQ(compared, 2 * 2 * kFields.size());
  H5Fclose(f.id);
  f.id = -1;
  fs::remove_all(dir);
}

TEST(FieldWriter, XdmfNamesTheDatasetsThatExist) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const fs::path dir = fresh_dir("xdmf");
  std::vector<size_t> grids_after;
  {
    sph::FieldWriter w(dir.string(), false);
    sph::Particles p = particle_set(3);
    w.write(p, 0.0);
    grids_after.push_back(count(read_text(dir / "fields.xdmf"), "GridType=\"Uniform\""));
    p.resize(p.size() - 1);  // the last real particle gone: the second snapshot holds 5
    w.write(p, 0.25);
    grids_after.push_back(count(read_text(dir / "fields.xdmf"), "GridType=\"Uniform\""));
  }
  EXPECT_EQ(grids_after, (std::vector<size_t>{1, 2}));  // rewritten after every snapshot
  EXPECT_FALSE(fs::exists(dir / "fields.xdmf.tmp"));
  const std::string xdmf = read_text(dir / "fields.xdmf");
  H5File f((dir / "fields.h5").string());
  ASSERT_GE(f.id, 0);
  EXPECT_FALSE(link_exists(f.id, "/snapshot_0000/dummy"));  // not asked for

  // Every DataItem: its dataset exists in the snapshot file it names, is 1-D double, has the
  // size the item states, and is the dataset the index fields.h5 shows at /snapshot_NNNN/field.
  const std::regex item(
      R"re(<DataItem Dimensions="(\d+)"[^>]*>fields/(snapshot_\d{4})\.h5:/([^<]+)</DataItem>)re");
  std::map<std::string, std::set<std::string>> named;  // snapshot -> field names
  size_t items = 0, missing = 0;
  for (auto it = std::sregex_iterator(xdmf.begin(), xdmf.end(), item); it != std::sregex_iterator(); ++it) {
    ++items;
    const std::string snap = (*it)[2], field = (*it)[3];
    const size_t n = std::stoul((*it)[1]);
    H5File s((dir / "fields" / (snap + ".h5")).string());
    std::vector<double> v, via_index;
    if (s.id < 0 || !read_dataset(s.id, "/" + field, v) || !read_dataset(f.id, "/" + snap + "/" + field, via_index)) {
      ++missing;
      ADD_FAILURE() << "the XDMF names " << snap << ".h5:/" << field << ", which is not a dataset there and in fields.h5";
      continue;
    }
    EXPECT_TRUE(bitwise_equal(v, via_index)) << snap << "/" << field;
    EXPECT_EQ(v.size(), n) << snap << "/" << field;
    EXPECT_EQ(n, snap == "snapshot_0000" ? 6u : 5u) << snap << "/" << field;
    named[snap].insert(field);
  }
  std::printf("XDMF: %zu data items, %zu name no dataset; fields named per snapshot: %zu and %zu "
              "(expected %zu)\n", items, missing, named["snapshot_0000"].size(),
              named["snapshot_0001"].size(), kFields.size());
  EXPECT_EQ(items, 2 * kFields.size());
  const std::set<std::string> all(kFields.begin(), kFields.end());
  EXPECT_EQ(named["snapshot_0000"], all);  // and every field written is named
  EXPECT_EQ(named["snapshot_0001"], all);
  EXPECT_NE(xdmf.find("<Time Value=\"0\"/>"), std::string::npos);
  EXPECT_NE(xdmf.find("<Time Value=\"0.25\"/>"), std::string::npos);
  EXPECT_EQ(links_in(f.id, "/snapshot_0001"), kFields.size());
  H5Fclose(f.id);
  f.id = -1;
  fs::remove_all(dir);
}

TEST(FieldWriter, UnwritableDirectoryThrows) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  EXPECT_THROW(sph::FieldWriter("/nonexistent/slope_field_writer", false), std::runtime_error);
}

namespace {

size_t snapshot_files(const fs::path& dir) {
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir / "fields")) n += e.path().extension() == ".h5";
  return n;
}

// What a checkpoint records of a writer (checkpoint.h), and the writer a resume from it makes.
struct WriterRecord {
  std::vector<double> times;
  std::vector<size_t> counts, dummies;
  std::vector<std::string> names;
  explicit WriterRecord(const sph::FieldWriter& w)
      : times(w.times()), counts(w.counts()), dummies(w.dummy_counts()), names(w.field_names()) {}
  std::unique_ptr<sph::FieldWriter> resume(const fs::path& dir, bool with_dummies, std::string* warning) const {
    return std::make_unique<sph::FieldWriter>(dir.string(), with_dummies, times, counts, dummies, names, warning);
  }
};

}  // namespace

TEST(FieldWriter, ResumeKeepsTheCheckpointsSnapshotsAndRemovesLaterOnes) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const fs::path dir = fresh_dir("resume");
  sph::Particles p = particle_set(4);
  std::unique_ptr<WriterRecord> checkpoint;
  {
    sph::FieldWriter w(dir.string(), true);
    for (double t : {0.0, 0.1, 0.2}) {
      w.write(p, t);
      if (t < 0.15) checkpoint = std::make_unique<WriterRecord>(w);  // after the second snapshot
    }
  }
  EXPECT_EQ(snapshot_files(dir), 3u);
  std::string warning;
  auto r = checkpoint->resume(dir, true, &warning);
  EXPECT_EQ(warning, "");
  EXPECT_EQ(snapshot_files(dir), 2u);  // the third, written after the checkpoint, is gone
  p = particle_set(5);
  r->write(p, 0.15);
  H5File f((dir / "fields.h5").string());
  ASSERT_GE(f.id, 0);
  EXPECT_EQ(links_in(f.id, "/"), 3u);
  double t = -1;
  ASSERT_TRUE(read_time(f.id, "/snapshot_0002", t));
  EXPECT_EQ(t, 0.15);
  std::vector<double> x;
  ASSERT_TRUE(read_dataset(f.id, "/snapshot_0002/x", x));
  EXPECT_TRUE(bitwise_equal(x, expected_fields(p, sph::Kind::real)["x"]));
  EXPECT_EQ(count(read_text(dir / "fields.xdmf"), "GridType=\"Uniform\""), 3u);
  std::printf("resumed after snapshot 2 of 3: %zu snapshot files, the third rewritten at t = %g\n",
              snapshot_files(dir), t);
  fs::remove_all(dir);
}

TEST(FieldWriter, ResumeLeavesOutAMissingSnapshotAndSaysSo) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const fs::path dir = fresh_dir("lost");
  sph::Particles p = particle_set(6);
  std::unique_ptr<WriterRecord> checkpoint;
  {
    sph::FieldWriter w(dir.string(), false);
    w.write(p, 0.0);
    w.write(p, 0.5);
    checkpoint = std::make_unique<WriterRecord>(w);
  }
  fs::remove(dir / "fields" / "snapshot_0000.h5");
  std::string warning;
  auto r = checkpoint->resume(dir, false, &warning);
  std::printf("warning: %s\n", warning.c_str());
  EXPECT_NE(warning.find("snapshot_0000"), std::string::npos);
  EXPECT_EQ(warning.find("snapshot_0001"), std::string::npos);
  r->write(p, 1.0);
  H5File f((dir / "fields.h5").string());
  ASSERT_GE(f.id, 0);
  EXPECT_EQ(links_in(f.id, "/"), 2u);  // snapshot_0001 and the new snapshot_0002
  EXPECT_FALSE(link_exists(f.id, "/snapshot_0000"));
  EXPECT_TRUE(link_exists(f.id, "/snapshot_0002"));
  const std::string xdmf = read_text(dir / "fields.xdmf");
  EXPECT_EQ(count(xdmf, "GridType=\"Uniform\""), 2u);
  EXPECT_EQ(count(xdmf, "snapshot_0000"), 0u);
  fs::remove_all(dir);
}

TEST(FieldWriter, NewRunRemovesAnEarlierRunsSnapshots) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const fs::path dir = fresh_dir("again");
  sph::Particles p = particle_set(7);
  {
    sph::FieldWriter w(dir.string(), false);
    for (double t : {0.0, 0.1, 0.2}) w.write(p, t);
  }
  sph::FieldWriter w(dir.string(), false);
  EXPECT_EQ(snapshot_files(dir), 0u);
  {
    H5File f((dir / "fields.h5").string());
    ASSERT_GE(f.id, 0);
    EXPECT_EQ(links_in(f.id, "/"), 0u);
  }
  w.write(p, 3.0);
  H5File f((dir / "fields.h5").string());
  double t = -1;
  EXPECT_EQ(links_in(f.id, "/"), 1u);
  ASSERT_TRUE(read_time(f.id, "/snapshot_0000", t));
  EXPECT_EQ(t, 3.0);
  fs::remove_all(dir);
}
