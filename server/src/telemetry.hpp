#pragma once
// Telemetry encoding: one frame serialized once per distinct selection (clients with the same subscription share the
// text; each appends its own dropped-frame count).
#include <string>
#include <unordered_map>
#include <vector>

#include "session.hpp"
#include "sim_host.hpp"

namespace marops::server {

class TelemetryEncoder {
 public:
  // Starts a new frame (forgets the texts of the previous one).
  void begin(const Frame& frame);
  // The telemetry message of this frame for the subscription.
  std::string message(const Subscription& subscription);

 private:
  const Frame* frame_ = nullptr;
  std::unordered_map<std::string, std::string> prefixes_;
  std::vector<double> scratch_;
};

}  // namespace marops::server
