#pragma once
// The parent side of an isolated FMU: the same Component as the in-process import (its description built from the
// same modelDescription.xml, core_description.hpp), each call forwarded over the shared-memory channel
// (channel.hpp) to the host process (host/host_main.cpp), which runs the in-process import. The FMU's log messages
// come back through the channel's log area into this process's log sink. A child that crashes, aborts, exits or does
// not answer within the timeout (then killed) fails the call with Error(model) naming the instance, the FMU, the call,
// the simulation time and how the child ended; the child is always reaped.
#include <memory>
#include <string>

#include "channel.hpp"
#include "description.hpp"
#include "host_process.hpp"
#include "marops/fmi/fmu.hpp"

namespace marops::fmi {

class IsolatedComponent final : public Component {
 public:
  // Starts the host process and waits until it has loaded the FMU (its error, if any, is thrown as the child's).
  IsolatedComponent(FmuDescription fmu, const std::string& fmu_path, const std::string& cache_directory,
                    const ImportOptions& options);
  ~IsolatedComponent() override;  // asks the child to free the FMU and quit; kills it after the timeout

  const ModelDescription& description() const override { return description_; }
  LifecycleState lifecycle_state() const override { return state_; }
  MAROPS_COMPONENT_FINAL_OVERRIDES

 private:
  channel::Writer request() const { return {region_.request(), channel::area_bytes}; }
  // Sends the request (its payload already written) and waits for the reply; throws the child's error or the loss
  // of the child. Returns a reader over the reply.
  channel::Reader call(channel::Operation operation, std::size_t request_size) const;
  channel::Reader await(channel::Operation operation) const;
  void drain_log() const;
  [[noreturn]] void lost(channel::Operation operation, const std::string& what) const;
  void require_child(channel::Operation operation) const;
  std::string who() const;
  template <class T>
  void get_values(channel::Operation operation, const value_ref* refs, std::size_t n, T* values) const;
  template <class T>
  void set_values(channel::Operation operation, const value_ref* refs, std::size_t n, const T* values);

  FmuDescription fmu_;
  ModelDescription description_;
  LogSink log_;
  long long timeout_ns_;
  double timeout_s_;
  channel::Region region_;
  mutable std::unique_ptr<HostProcess> process_;
  mutable std::uint32_t sequence_ = 0;
  mutable LifecycleState state_ = LifecycleState::instantiated;
  std::string instance_;
  time_ns now_ = 0;
  mutable std::string last_message_;
};

}  // namespace marops::fmi
