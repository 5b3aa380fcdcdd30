#include "telemetry.hpp"

namespace marops::server {

void TelemetryEncoder::begin(const Frame& frame) {
  frame_ = &frame;
  prefixes_.clear();
}

std::string TelemetryEncoder::message(const Subscription& s) {
  auto it = prefixes_.find(s.key);
  if (it == prefixes_.end()) {
    const auto& values = frame_->values;
    scratch_.resize(s.selection.size());
    for (std::size_t k = 0; k < s.selection.size(); ++k) scratch_[k] = values[s.selection[k]];
    std::string prefix;
    protocol::telemetry_prefix(prefix, to_seconds(frame_->time), frame_->step, scratch_.data(),
                               scratch_.size());
    it = prefixes_.emplace(s.key, std::move(prefix)).first;
  }
  std::string text = it->second;
  protocol::finish_telemetry(text, s.dropped);
  return text;
}

}  // namespace marops::server
