#include "hdf5_io.h"

namespace sph::h5 {

namespace {

[[noreturn]] void fail(const std::string& what) { throw std::runtime_error("HDF5: " + what); }

}  // namespace

Group Group::create(hid_t parent, const std::string& name) {
  const hid_t g = H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) fail("cannot create group " + name);
  return Group(g);
}

Group Group::open(hid_t parent, const std::string& name) {
  const hid_t g = H5Gopen2(parent, name.c_str(), H5P_DEFAULT);
  if (g < 0) fail("no group " + name);
  return Group(g);
}

Group::~Group() {
  if (id_ >= 0) H5Gclose(id_);
}

void write_raw(hid_t parent, const std::string& name, hid_t type, size_t n, const void* data) {
  const hsize_t dims = n;
  const hid_t space = H5Screate_simple(1, &dims, nullptr);
  const hid_t set = H5Dcreate2(parent, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Sclose(space);
  if (set < 0) fail("cannot create dataset " + name);
  const herr_t status = n > 0 ? H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) : 0;
  H5Dclose(set);
  if (status < 0) fail("cannot write dataset " + name);
}

size_t length(hid_t parent, const std::string& name) {
  const hid_t set = H5Dopen2(parent, name.c_str(), H5P_DEFAULT);
  if (set < 0) fail("no dataset " + name);
  const hid_t space = H5Dget_space(set);
  hsize_t dims = 0;
  const int rank = H5Sget_simple_extent_dims(space, &dims, nullptr);
  H5Sclose(space);
  H5Dclose(set);
  if (rank != 1) fail("dataset " + name + " is not one-dimensional");
  return static_cast<size_t>(dims);
}

void read_raw(hid_t parent, const std::string& name, hid_t type, size_t n, void* data) {
  if (length(parent, name) != n) fail("dataset " + name + " has another length");
  const hid_t set = H5Dopen2(parent, name.c_str(), H5P_DEFAULT);
  // The stored type must be the requested one: no conversion may change a value.
  const hid_t stored = H5Dget_type(set);
  const bool same = H5Tequal(stored, type) > 0;
  H5Tclose(stored);
  const herr_t status = !same ? -1 : n > 0 ? H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) : 0;
  H5Dclose(set);
  if (!same) fail("dataset " + name + " has another element type");
  if (status < 0) fail("cannot read dataset " + name);
}

void write_attribute_raw(hid_t object, const std::string& name, hid_t type, const void* value) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Sclose(space);
  if (attr < 0) fail("cannot create attribute " + name);
  const herr_t status = H5Awrite(attr, type, value);
  H5Aclose(attr);
  if (status < 0) fail("cannot write attribute " + name);
}

void read_attribute_raw(hid_t object, const std::string& name, hid_t type, void* value) {
  const hid_t attr = H5Aopen(object, name.c_str(), H5P_DEFAULT);
  if (attr < 0) fail("no attribute " + name);
  const hid_t stored = H5Aget_type(attr);
  const bool same = H5Tequal(stored, type) > 0;
  H5Tclose(stored);
  const herr_t status = same ? H5Aread(attr, type, value) : -1;
  H5Aclose(attr);
  if (!same) fail("attribute " + name + " has another type");
  if (status < 0) fail("cannot read attribute " + name);
}

void write_string_attribute(hid_t object, const std::string& name, const std::string& value) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.empty() ? 1 : value.size());
  H5Tset_strpad(type, H5T_STR_NULLPAD);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Sclose(space);
  herr_t status = -1;
  if (attr >= 0) {
    const std::string padded = value.empty() ? std::string(1, '\0') : value;
    status = H5Awrite(attr, type, padded.data());
    H5Aclose(attr);
  }
  H5Tclose(type);
  if (status < 0) fail("cannot write attribute " + name);
}

std::string read_string_attribute(hid_t object, const std::string& name) {
  const hid_t attr = H5Aopen(object, name.c_str(), H5P_DEFAULT);
  if (attr < 0) fail("no attribute " + name);
  const hid_t type = H5Aget_type(attr);
  const bool is_string = H5Tget_class(type) == H5T_STRING && H5Tis_variable_str(type) == 0;
  const size_t size = is_string ? H5Tget_size(type) : 0;
  std::string v(size, '\0');
  const herr_t status = is_string ? H5Aread(attr, type, v.data()) : -1;
  H5Tclose(type);
  H5Aclose(attr);
  if (status < 0) fail("attribute " + name + " is not a fixed-length string");
  v.resize(v.find('\0') == std::string::npos ? v.size() : v.find('\0'));
  return v;
}

std::vector<std::string> attribute_names(hid_t object) {
  std::vector<std::string> names;
  auto collect = [](hid_t, const char* name, const H5A_info_t*, void* out) -> herr_t {
    static_cast<std::vector<std::string>*>(out)->emplace_back(name);
    return 0;
  };
  if (H5Aiterate2(object, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect, &names) < 0)
    fail("cannot list attributes");
  return names;
}

}  // namespace sph::h5
