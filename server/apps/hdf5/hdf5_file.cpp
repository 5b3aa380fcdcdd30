#include "hdf5_file.hpp"

#include "marops/core/error.hpp"

namespace marops::app::hdf5 {

namespace {

// A one-dimensional dataspace of n elements (a scalar one for n = 0 is never wanted: attributes use H5Screate).
Handle space(hsize_t n, const std::string& path) {
  return Handle(check(H5Screate_simple(1, &n, nullptr), "creating a dataspace", path), H5Sclose);
}

// Variable-length UTF-8 strings.
Handle text_type(const std::string& path) {
  Handle t(check(H5Tcopy(H5T_C_S1), "copying the string type", path), H5Tclose);
  check(H5Tset_size(t.get(), H5T_VARIABLE), "sizing the string type", path);
  check(H5Tset_cset(t.get(), H5T_CSET_UTF8), "setting UTF-8", path);
  return t;
}

void scalar_attribute(hid_t object, const std::string& name, hid_t type, const void* value, const std::string& path) {
  Handle s(check(H5Screate(H5S_SCALAR), "creating a scalar dataspace", path), H5Sclose);
  Handle a(check(H5Acreate2(object, name.c_str(), type, s.get(), H5P_DEFAULT, H5P_DEFAULT), "creating attribute " + name, path),
           H5Aclose);
  check(H5Awrite(a.get(), type, value), "writing attribute " + name, path);
}

std::vector<const char*> c_strings(const std::vector<std::string>& values) {
  std::vector<const char*> p;
  p.reserve(values.size());
  for (const auto& v : values) p.push_back(v.c_str());
  return p;
}

}  // namespace

Handle& Handle::operator=(Handle&& other) noexcept {
  if (this != &other) {
    reset();
    id_ = other.id_;
    close_ = other.close_;
    other.id_ = H5I_INVALID_HID;
  }
  return *this;
}

void Handle::reset() {
  if (id_ >= 0 && close_) close_(id_);
  id_ = H5I_INVALID_HID;
}

hid_t check(hid_t status, const std::string& what, const std::string& path) {
  if (status < 0) throw Error(ErrorCategory::io, "HDF5: " + what + " failed in '" + path + "'");
  return status;
}

Handle create_file(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are thrown, not printed
  return Handle(check(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), "creating the file", path),
                H5Fclose);
}

Handle create_group(hid_t parent, const std::string& name, const std::string& path) {
  return Handle(check(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "creating group " + name, path),
                H5Gclose);
}

void attribute(hid_t object, const std::string& name, const std::string& value, const std::string& path) {
  const Handle t = text_type(path);
  const char* p = value.c_str();
  scalar_attribute(object, name, t.get(), &p, path);
}

void attribute(hid_t object, const std::string& name, double value, const std::string& path) {
  scalar_attribute(object, name, H5T_NATIVE_DOUBLE, &value, path);
}

void attribute(hid_t object, const std::string& name, std::int64_t value, const std::string& path) {
  scalar_attribute(object, name, H5T_NATIVE_INT64, &value, path);
}

void attribute(hid_t object, const std::string& name, std::uint64_t value, const std::string& path) {
  scalar_attribute(object, name, H5T_NATIVE_UINT64, &value, path);
}

void attribute(hid_t object, const std::string& name, const std::vector<std::string>& values, const std::string& path) {
  const Handle t = text_type(path);
  const Handle s = space(values.size(), path);
  Handle a(check(H5Acreate2(object, name.c_str(), t.get(), s.get(), H5P_DEFAULT, H5P_DEFAULT), "creating attribute " + name, path),
           H5Aclose);
  const auto p = c_strings(values);
  check(H5Awrite(a.get(), t.get(), p.data()), "writing attribute " + name, path);
}

namespace {
Handle whole(hid_t parent, const std::string& name, hid_t type, hsize_t n, const void* data, const std::string& path) {
  const Handle s = space(n, path);
  Handle d(check(H5Dcreate2(parent, name.c_str(), type, s.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                 "creating dataset " + name, path),
           H5Dclose);
  if (n > 0) check(H5Dwrite(d.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "writing dataset " + name, path);
  return d;
}
}  // namespace

Handle write_dataset(hid_t parent, const std::string& name, const std::vector<double>& values, const std::string& path) {
  return whole(parent, name, H5T_NATIVE_DOUBLE, values.size(), values.data(), path);
}

Handle write_dataset(hid_t parent, const std::string& name, const std::vector<std::int64_t>& values, const std::string& path) {
  return whole(parent, name, H5T_NATIVE_INT64, values.size(), values.data(), path);
}

Handle write_dataset(hid_t parent, const std::string& name, const std::vector<std::uint64_t>& values, const std::string& path) {
  return whole(parent, name, H5T_NATIVE_UINT64, values.size(), values.data(), path);
}

Handle write_dataset(hid_t parent, const std::string& name, const std::vector<std::string>& values, const std::string& path) {
  const Handle t = text_type(path);
  const auto p = c_strings(values);
  return whole(parent, name, t.get(), values.size(), p.data(), path);
}

Handle create_extendible(hid_t parent, const std::string& name, hsize_t chunk_rows, const std::string& path) {
  hsize_t zero = 0, unlimited = H5S_UNLIMITED;
  Handle s(check(H5Screate_simple(1, &zero, &unlimited), "creating a dataspace", path), H5Sclose);
  Handle plist(check(H5Pcreate(H5P_DATASET_CREATE), "creating a property list", path), H5Pclose);
  check(H5Pset_chunk(plist.get(), 1, &chunk_rows), "setting the chunk size", path);
  // Byte shuffle and deflate (zlib, level 1), which h5py, MATLAB and every HDF5 build read: constant and slowly varying
  // columns shrink to a fraction; left out where this HDF5 has no deflate.
  if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0) {
    check(H5Pset_shuffle(plist.get()), "setting the shuffle filter", path);
    check(H5Pset_deflate(plist.get(), 1), "setting the deflate filter", path);
  }
  return Handle(check(H5Dcreate2(parent, name.c_str(), H5T_IEEE_F64LE, s.get(), H5P_DEFAULT, plist.get(), H5P_DEFAULT),
                      "creating dataset " + name, path),
                H5Dclose);
}

void append(hid_t dataset, hsize_t at, const double* values, hsize_t n, const std::string& path) {
  if (n == 0) return;
  const hsize_t size = at + n;
  check(H5Dset_extent(dataset, &size), "extending a dataset", path);
  Handle file_space(check(H5Dget_space(dataset), "reading a dataspace", path), H5Sclose);
  check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, &at, nullptr, &n, nullptr), "selecting rows", path);
  const Handle memory = space(n, path);
  check(H5Dwrite(dataset, H5T_NATIVE_DOUBLE, memory.get(), file_space.get(), H5P_DEFAULT, values), "appending rows", path);
}

std::string dataset_name(const std::string& full_name) {
  if (full_name == ".") return "%2E";
  std::string out;
  for (char c : full_name) {
    if (c == '%') out += "%25";
    else if (c == '/') out += "%2F";
    else out += c;
  }
  return out;
}

}  // namespace marops::app::hdf5
