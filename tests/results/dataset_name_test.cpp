// The one mapping of a variable's full name to an HDF5 dataset name (server/apps/hdf5/hdf5_file.hpp, docs/results.md).
#include <gtest/gtest.h>

#include "hdf5/hdf5_file.hpp"

namespace marops::app::hdf5 {
namespace {

TEST(DatasetName, KeepsDotsAndBracketsAndEncodesSlashAndPercent) {
  EXPECT_EQ(dataset_name("vesselModel.cgShipMotion.angularDisplacement.roll"),
            "vesselModel.cgShipMotion.angularDisplacement.roll");
  EXPECT_EQ(dataset_name("crane.state[3]"), "crane.state[3]");
  EXPECT_EQ(dataset_name("fmu.a/b"), "fmu.a%2Fb");
  EXPECT_EQ(dataset_name("fmu.50%/s"), "fmu.50%25%2Fs");
  EXPECT_EQ(dataset_name("."), "%2E");
}

}  // namespace
}  // namespace marops::app::hdf5
