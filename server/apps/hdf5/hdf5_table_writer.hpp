#pragma once
// A ResultTable (result_table.hpp) as an HDF5 file: the table's attributes on the file, each column a one-dimensional
// dataset at its path (groups made as needed, every part mapped by dataset_name) with its attributes. Throws Error(io)
// naming the file.
#include <string>

#include "result_table.hpp"

namespace marops::app::hdf5 {

void write_table(const std::string& path, const ResultTable& table);

}  // namespace marops::app::hdf5
