#pragma once
// A hand-driven clock for the session rules (marops.v1 and Foxglove): time moves only when a test advances it.
#include <chrono>

#include "clock.hpp"

namespace marops::server {

class FakeClock : public Clock {
 public:
  time_point now() const override { return now_; }
  void advance(std::chrono::nanoseconds d) { now_ += d; }

 private:
  time_point now_{std::chrono::seconds(1000)};
};

}  // namespace marops::server
