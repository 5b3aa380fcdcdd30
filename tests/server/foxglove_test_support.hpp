#pragma once
// Helpers of the Foxglove tests (foxglove_test.cpp, foxglove_session_test.cpp): a hand-driven clock, catalogue entries.
#include <chrono>
#include <string>

#include "fake_clock.hpp"
#include "marops/protocol/catalogue.hpp"

namespace marops::server::foxglove_test {

using marops::server::FakeClock;

inline protocol::VariableInfo variable(const std::string& name, Causality causality, VariableType type = VariableType::real,
                                const std::string& unit = "") {
  protocol::VariableInfo v;
  v.name = name;
  v.type = type;
  v.causality = causality;
  v.unit = unit;
  v.description = "the " + name;
  v.handle = VariableHandle{0, type, 0, causality};
  return v;
}

}  // namespace marops::server::foxglove_test
