#pragma once
// The clock the session rules read (rate limit, dead-man): the steady clock in the server, a hand-driven one in tests.
#include <chrono>

namespace marops::server {

class Clock {
 public:
  using time_point = std::chrono::steady_clock::time_point;
  virtual ~Clock() = default;
  virtual time_point now() const = 0;
};

class SteadyClock : public Clock {
 public:
  time_point now() const override { return std::chrono::steady_clock::now(); }
};

}  // namespace marops::server
