#pragma once
// The HDF5 C API in the few shapes the result files need (docs/results.md): owned handles, attributes (text, numbers,
// lists of text), one-dimensional datasets of float64, int64 and text, and the one mapping of a variable's name to a
// dataset name. Every failure throws Error(io) naming the file. Only the files of apps/hdf5/ include HDF5.
#include <cstdint>
#include <string>
#include <vector>

#include <hdf5.h>

namespace marops::app::hdf5 {

// An owned HDF5 identifier, closed with the function it was made for (H5Fclose, H5Gclose, H5Dclose, ...).
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer close) : id_(id), close_(close) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept : id_(other.id_), close_(other.close_) { other.id_ = H5I_INVALID_HID; }
  Handle& operator=(Handle&& other) noexcept;
  ~Handle() { reset(); }
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  void reset();

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer close_ = nullptr;
};

// Throws Error(io) "HDF5: WHAT in 'PATH'" when status is negative; returns it otherwise.
hid_t check(hid_t status, const std::string& what, const std::string& path);

// A file created (truncated) for writing; HDF5's own error printing is switched off (errors are thrown instead).
Handle create_file(const std::string& path);
Handle create_group(hid_t parent, const std::string& name, const std::string& path);

// Attributes on a file, group or dataset.
void attribute(hid_t object, const std::string& name, const std::string& value, const std::string& path);
void attribute(hid_t object, const std::string& name, double value, const std::string& path);
void attribute(hid_t object, const std::string& name, std::int64_t value, const std::string& path);
void attribute(hid_t object, const std::string& name, std::uint64_t value, const std::string& path);
void attribute(hid_t object, const std::string& name, const std::vector<std::string>& values, const std::string& path);

// Whole one-dimensional datasets.
Handle write_dataset(hid_t parent, const std::string& name, const std::vector<double>& values, const std::string& path);
Handle write_dataset(hid_t parent, const std::string& name, const std::vector<std::int64_t>& values, const std::string& path);
Handle write_dataset(hid_t parent, const std::string& name, const std::vector<std::uint64_t>& values, const std::string& path);
Handle write_dataset(hid_t parent, const std::string& name, const std::vector<std::string>& values, const std::string& path);

// A float64 dataset of unlimited length, chunked by chunk_rows, empty at first; append() extends it.
Handle create_extendible(hid_t parent, const std::string& name, hsize_t chunk_rows, const std::string& path);
// Appends values[0..n-1] at row `at` (the dataset's length so far).
void append(hid_t dataset, hsize_t at, const double* values, hsize_t n, const std::string& path);

// A variable's full name as a dataset name: '%' becomes "%25" and '/' becomes "%2F" (percent-encoding of the two
// characters, so the name reads back unchanged); every other character, '.' and brackets included, stays. A name that is
// "." alone (HDF5's current group) becomes "%2E".
std::string dataset_name(const std::string& full_name);

}  // namespace marops::app::hdf5
