#pragma once
// Reads back what marops writes as HDF5 (docs/results.md) with the HDF5 C API alone, independently of the writer:
// whole one-dimensional datasets (float64, int64, text) and text or number attributes. Failures are test failures
// (an empty value and a recorded message), so a missing dataset or attribute names itself.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace marops::h5_test {

class File {
 public:
  explicit File(const std::string& path) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    id_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  }
  ~File() {
    if (id_ >= 0) H5Fclose(id_);
  }
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  bool ok() const { return id_ >= 0; }
  hid_t id() const { return id_; }
  bool has(const std::string& path) const { return H5Lexists(id_, path.c_str(), H5P_DEFAULT) > 0; }

  std::vector<double> doubles(const std::string& path) const { return read<double>(path, H5T_NATIVE_DOUBLE); }
  std::vector<std::int64_t> integers(const std::string& path) const { return read<std::int64_t>(path, H5T_NATIVE_INT64); }

  std::vector<std::string> texts(const std::string& path) const {
    std::vector<std::string> out;
    const hid_t d = H5Dopen2(id_, path.c_str(), H5P_DEFAULT);
    if (d < 0) {
      ADD_FAILURE() << "no dataset " << path;
      return out;
    }
    const hid_t space = H5Dget_space(d);
    const auto n = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space));
    const hid_t type = text_type();
    std::vector<char*> p(n, nullptr);
    if (n > 0 && H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, p.data()) < 0) ADD_FAILURE() << "cannot read " << path;
    for (char* s : p) out.emplace_back(s ? s : "");
    if (n > 0) H5Dvlen_reclaim(type, space, H5P_DEFAULT, p.data());
    H5Tclose(type);
    H5Sclose(space);
    H5Dclose(d);
    return out;
  }

  // A text attribute (scalar) of the object at path ("/" for the file).
  std::string text_attribute(const std::string& path, const std::string& name) const {
    const hid_t a = H5Aopen_by_name(id_, path.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
    if (a < 0) {
      ADD_FAILURE() << "no attribute " << name << " on " << path;
      return {};
    }
    const hid_t type = text_type();
    char* p = nullptr;
    std::string out;
    if (H5Aread(a, type, &p) < 0) ADD_FAILURE() << "cannot read attribute " << name << " on " << path;
    else out = p ? p : "";
    if (p) H5free_memory(p);
    H5Tclose(type);
    H5Aclose(a);
    return out;
  }

  double number_attribute(const std::string& path, const std::string& name) const {
    const hid_t a = H5Aopen_by_name(id_, path.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
    double x = -1;
    if (a < 0 || H5Aread(a, H5T_NATIVE_DOUBLE, &x) < 0) ADD_FAILURE() << "no number attribute " << name << " on " << path;
    if (a >= 0) H5Aclose(a);
    return x;
  }

  // Whether the dataset is chunked with an unlimited first dimension (written as the run goes).
  bool extendible(const std::string& path) const {
    const hid_t d = H5Dopen2(id_, path.c_str(), H5P_DEFAULT);
    if (d < 0) return false;
    const hid_t plist = H5Dget_create_plist(d);
    const bool chunked = H5Pget_layout(plist) == H5D_CHUNKED;
    const hid_t space = H5Dget_space(d);
    hsize_t size = 0, max = 0;
    H5Sget_simple_extent_dims(space, &size, &max);
    H5Sclose(space);
    H5Pclose(plist);
    H5Dclose(d);
    return chunked && max == H5S_UNLIMITED;
  }

 private:
  static hid_t text_type() {
    const hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, H5T_VARIABLE);
    H5Tset_cset(t, H5T_CSET_UTF8);
    return t;
  }
  template <class T>
  std::vector<T> read(const std::string& path, hid_t type) const {
    std::vector<T> out;
    const hid_t d = H5Dopen2(id_, path.c_str(), H5P_DEFAULT);
    if (d < 0) {
      ADD_FAILURE() << "no dataset " << path;
      return out;
    }
    const hid_t space = H5Dget_space(d);
    out.resize(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
    if (!out.empty() && H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0) ADD_FAILURE() << "cannot read " << path;
    H5Sclose(space);
    H5Dclose(d);
    return out;
  }
  hid_t id_ = -1;
};

}  // namespace marops::h5_test
