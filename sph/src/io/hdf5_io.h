// Small typed helpers over the HDF5 C API for the solver's own files (fields.h5, checkpoint.h5).
//
// Owns the mapping from C++ element types to HDF5 native types and the handle lifetimes
// (every hid_t opened here is closed here). Values are written in native types, so a double
// read back is the same bits (infinities and NaNs included). Failures throw std::runtime_error
// naming the object.
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace sph::h5 {

template <typename T>
hid_t native_type() {
  if constexpr (std::is_enum_v<T>) return native_type<std::underlying_type_t<T>>();
  else if constexpr (std::is_same_v<T, double>) return H5T_NATIVE_DOUBLE;
  else if constexpr (std::is_same_v<T, uint8_t>) return H5T_NATIVE_UINT8;
  else if constexpr (std::is_same_v<T, int16_t>) return H5T_NATIVE_INT16;
  else if constexpr (std::is_same_v<T, int32_t>) return H5T_NATIVE_INT32;
  else if constexpr (std::is_same_v<T, uint32_t>) return H5T_NATIVE_UINT32;
  else if constexpr (std::is_same_v<T, int64_t>) return H5T_NATIVE_INT64;
  else if constexpr (std::is_same_v<T, uint64_t>) return H5T_NATIVE_UINT64;
  else static_assert(sizeof(T) == 0, "no HDF5 type for this element type");
}

// A group created (or opened) under `parent`, closed at scope exit.
class Group {
public:
  static Group create(hid_t parent, const std::string& name);
  static Group open(hid_t parent, const std::string& name);
  ~Group();
  Group(Group&& o) noexcept : id_(o.id_) { o.id_ = -1; }
  Group(const Group&) = delete;
  Group& operator=(const Group&) = delete;
  hid_t id() const { return id_; }

private:
  explicit Group(hid_t id) : id_(id) {}
  hid_t id_;
};

void write_raw(hid_t parent, const std::string& name, hid_t type, size_t n, const void* data);
// Reads a one-dimensional dataset of `type` into data (n elements); throws if its length is not n.
void read_raw(hid_t parent, const std::string& name, hid_t type, size_t n, void* data);
size_t length(hid_t parent, const std::string& name);

template <typename T>
void write_vector(hid_t parent, const std::string& name, const std::vector<T>& v) {
  write_raw(parent, name, native_type<T>(), v.size(), v.data());
}
template <typename T>
std::vector<T> read_vector(hid_t parent, const std::string& name) {
  std::vector<T> v(length(parent, name));
  read_raw(parent, name, native_type<T>(), v.size(), v.data());
  return v;
}

void write_attribute_raw(hid_t object, const std::string& name, hid_t type, const void* value);
void read_attribute_raw(hid_t object, const std::string& name, hid_t type, void* value);

template <typename T>
void write_attribute(hid_t object, const std::string& name, const T& value) {
  write_attribute_raw(object, name, native_type<T>(), &value);
}
template <typename T>
T read_attribute(hid_t object, const std::string& name) {
  T v;
  read_attribute_raw(object, name, native_type<T>(), &v);
  return v;
}
void write_string_attribute(hid_t object, const std::string& name, const std::string& value);
std::string read_string_attribute(hid_t object, const std::string& name);
// Names of the attributes of `object`, in byte order of the names.
std::vector<std::string> attribute_names(hid_t object);

}  // namespace sph::h5
