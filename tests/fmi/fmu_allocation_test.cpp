// A step of an imported FMU, with batched get and set of every connectable type, allocates no heap memory once
// initialized (counts calls of the global operator new: tests/common/allocation_counter; an FMU's own malloc is
// the FMU's). FMI 2 and FMI 3 Feedthrough, FMI 3 StateSpace (arrays).
#include "allocation_counter.hpp"
#include "fmu_test_support.hpp"

using fmu_test::Fmu;
using fmu_test::reference_fmu;

namespace {

struct Batch {
  std::vector<marops::value_ref> refs;
  std::vector<double> values;
};

Batch batch(const Fmu& fmu, const std::vector<std::string>& names) {
  Batch b;
  for (const auto& n : names) b.refs.push_back(fmu.var(n).reference);
  b.values.assign(names.size(), 0.5);
  return b;
}

}  // namespace

TEST(FmuAllocation, StepsAndBatchedTransfersDoNotAllocate) {
  for (int version : {2, 3}) {
    const std::string path = reference_fmu(version, "Feedthrough");
    FMU_OR_SKIP(path);
    Fmu fmu(path, 100.0);
    fmu.initialize();
    std::vector<std::string> real_in = {"Float64_continuous_input", "Float64_discrete_input"};
    std::vector<std::string> real_out = {"Float64_continuous_output", "Float64_discrete_output"};
    std::vector<std::string> int_in = {"Int32_input", "Enumeration_input"};
    std::vector<std::string> int_out = {"Int32_output", "Enumeration_output"};
    if (version == 3) {
      real_in.push_back("Float32_continuous_input");
      real_out.push_back("Float32_continuous_output");
      for (const char* t : {"Int8", "UInt8", "Int16", "UInt16", "UInt32", "Int64", "UInt64"}) {
        int_in.push_back(std::string(t) + "_input");
        int_out.push_back(std::string(t) + "_output");
      }
    }
    Batch ri = batch(fmu, real_in), ro = batch(fmu, real_out), ii = batch(fmu, int_in), io = batch(fmu, int_out);
    std::vector<std::int64_t> ints(ii.refs.size(), 1), ints_out(io.refs.size());
    const marops::value_ref b_in = fmu.var("Boolean_input").reference, b_out = fmu.var("Boolean_output").reference;
    bool flag = true, flag_out = false;
    auto& c = fmu.component();
    fmu.step(10000000);
    const long before = marops::testing::heap_allocations();
    for (int i = 0; i < 1000; ++i) {
      ri.values[0] = i;
      c.set_real(ri.refs.data(), ri.refs.size(), ri.values.data());
      c.set_integer(ii.refs.data(), ii.refs.size(), ints.data());
      c.set_boolean(&b_in, 1, &flag);
      fmu.step(10000000);
      c.get_real(ro.refs.data(), ro.refs.size(), ro.values.data());
      c.get_integer(io.refs.data(), io.refs.size(), ints_out.data());
      c.get_boolean(&b_out, 1, &flag_out);
    }
    EXPECT_EQ(marops::testing::heap_allocations() - before, 0) << "FMI " << version;
    EXPECT_EQ(ro.values[0], 999.0);
    EXPECT_TRUE(flag_out);
  }
}

TEST(FmuAllocation, ArrayElementsDoNotAllocate) {
  const std::string path = reference_fmu(3, "StateSpace");
  FMU_OR_SKIP(path);
  Fmu fmu(path, 100.0);
  fmu.initialize();
  Batch u = batch(fmu, {"u[1]", "u[3]"}), y = batch(fmu, {"y[1]", "y[2]", "y[3]"});
  auto& c = fmu.component();
  fmu.step(10000000);
  const long before = marops::testing::heap_allocations();
  for (int i = 0; i < 1000; ++i) {
    c.set_real(u.refs.data(), u.refs.size(), u.values.data());
    fmu.step(1000000);
    c.get_real(y.refs.data(), y.refs.size(), y.values.data());
  }
  EXPECT_EQ(marops::testing::heap_allocations() - before, 0);
}
