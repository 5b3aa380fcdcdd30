// The FMI 2.0 Co-Simulation FMUs the isolation tests build (tests/fmi/CMakeLists.txt), one binary per behaviour of
// doStep from t >= fail_at_s on (MAROPS_TEST_FMU_BEHAVIOUR): 0 well-behaved, 1 segfault, 2 abort, 3 endless loop,
// 4 exit(3) (a library that ends the process it runs in).
// The model: x' = k sin(x) + u, forward Euler over each communication step, from x(0) = 1; steps counts the steps,
// odd tells whether that count is odd. Before misbehaving, doStep logs "misbehaving at t = ...". The FMI 2.0
// functions are declared here from the standard's signatures (FMI 2.0.4, sections 2.1 and 4.2).
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstdint>
#include <cstring>

#ifndef MAROPS_TEST_FMU_BEHAVIOUR
#define MAROPS_TEST_FMU_BEHAVIOUR 0
#endif

extern "C" {

// FMI 2.0 types: a status is an int (0 OK, 1 Warning, 2 Discard, 3 Error, 4 Fatal, 5 Pending), booleans are int.
using Status = int;
using ValueReference = unsigned int;
using Boolean = int;
using String = const char*;
using Environment = void*;
using Logger = void (*)(Environment, String instance, Status, String category, String message, ...);
struct Callbacks {
  Logger logger;
  void* (*allocate)(std::size_t, std::size_t);
  void (*free)(void*);
  void (*step_finished)(Environment, Status);
  Environment environment;
};
constexpr Status ok = 0, error = 3;

}  // extern "C"

namespace {

struct Values {
  double x = 1.0;
  double u = 0.0;
  double k = 0.5;
  double fail_at_s = 0.5;
  int steps = 0;
};

struct Instance {
  Values values;
  Callbacks callbacks{};
  char name[64] = {};
};

Instance* of(void* c) { return static_cast<Instance*>(c); }

void log(Instance* m, Status status, const char* message) {
  if (m->callbacks.logger) m->callbacks.logger(m->callbacks.environment, m->name, status, "test", "%s", message);
}

void misbehave() {
#if MAROPS_TEST_FMU_BEHAVIOUR == 1
  volatile std::uintptr_t unmapped = 16;  // the first page is never mapped: SIGSEGV
  *reinterpret_cast<volatile int*>(unmapped) = 1;
#elif MAROPS_TEST_FMU_BEHAVIOUR == 2
  std::abort();
#elif MAROPS_TEST_FMU_BEHAVIOUR == 3
  volatile bool forever = true;
  while (forever) {
  }
#elif MAROPS_TEST_FMU_BEHAVIOUR == 4
  std::_Exit(3);
#endif
}

}  // namespace

#define EXPORT extern "C" __attribute__((visibility("default")))

EXPORT const char* fmi2GetTypesPlatform() { return "default"; }
EXPORT const char* fmi2GetVersion() { return "2.0"; }

EXPORT void* fmi2Instantiate(String name, int type, String, String, const Callbacks* callbacks, Boolean, Boolean) {
  if (type != 1) return nullptr;  // Co-Simulation only
  auto* m = new Instance;
  m->callbacks = *callbacks;
  std::snprintf(m->name, sizeof m->name, "%s", name ? name : "");
  return m;
}
EXPORT void fmi2FreeInstance(void* c) { delete of(c); }
EXPORT Status fmi2SetDebugLogging(void*, Boolean, std::size_t, const String[]) { return ok; }
EXPORT Status fmi2SetupExperiment(void*, Boolean, double, double, Boolean, double) { return ok; }
EXPORT Status fmi2EnterInitializationMode(void*) { return ok; }
EXPORT Status fmi2ExitInitializationMode(void*) { return ok; }
EXPORT Status fmi2Terminate(void*) { return ok; }
EXPORT Status fmi2Reset(void* c) {
  of(c)->values = Values{};
  return ok;
}

EXPORT Status fmi2GetReal(void* c, const ValueReference vr[], std::size_t n, double value[]) {
  const Values& v = of(c)->values;
  for (std::size_t i = 0; i < n; ++i) {
    switch (vr[i]) {
      case 0: value[i] = v.x; break;
      case 1: value[i] = v.u; break;
      case 2: value[i] = v.k; break;
      case 3: value[i] = v.fail_at_s; break;
      default: return error;
    }
  }
  return ok;
}
EXPORT Status fmi2SetReal(void* c, const ValueReference vr[], std::size_t n, const double value[]) {
  Values& v = of(c)->values;
  for (std::size_t i = 0; i < n; ++i) {
    switch (vr[i]) {
      case 1: v.u = value[i]; break;
      case 2: v.k = value[i]; break;
      case 3: v.fail_at_s = value[i]; break;
      default: return error;
    }
  }
  return ok;
}
EXPORT Status fmi2GetInteger(void* c, const ValueReference vr[], std::size_t n, int value[]) {
  for (std::size_t i = 0; i < n; ++i) {
    if (vr[i] != 0) return error;
    value[i] = of(c)->values.steps;
  }
  return ok;
}
EXPORT Status fmi2SetInteger(void*, const ValueReference[], std::size_t n, const int[]) { return n == 0 ? ok : error; }
EXPORT Status fmi2GetBoolean(void* c, const ValueReference vr[], std::size_t n, Boolean value[]) {
  for (std::size_t i = 0; i < n; ++i) {
    if (vr[i] != 0) return error;
    value[i] = of(c)->values.steps % 2;
  }
  return ok;
}
EXPORT Status fmi2SetBoolean(void*, const ValueReference[], std::size_t n, const Boolean[]) { return n == 0 ? ok : error; }
EXPORT Status fmi2GetString(void*, const ValueReference[], std::size_t n, String[]) { return n == 0 ? ok : error; }
EXPORT Status fmi2SetString(void*, const ValueReference[], std::size_t n, const String[]) { return n == 0 ? ok : error; }

EXPORT Status fmi2DoStep(void* c, double t, double dt, Boolean) {
  Instance* m = of(c);
  if (t >= m->values.fail_at_s && MAROPS_TEST_FMU_BEHAVIOUR != 0) {
    char text[96];
    std::snprintf(text, sizeof text, "misbehaving at t = %g s", t);
    log(m, ok, text);
    misbehave();
  }
  Values& v = m->values;
  v.x += dt * (v.k * std::sin(v.x) + v.u);
  ++v.steps;
  return ok;
}
EXPORT Status fmi2CancelStep(void*) { return error; }

// The FMU state: a copy of the values; serialized as their bytes.
EXPORT Status fmi2GetFMUstate(void* c, void** state) {
  if (!*state) *state = new Values;
  *static_cast<Values*>(*state) = of(c)->values;
  return ok;
}
EXPORT Status fmi2SetFMUstate(void* c, void* state) {
  of(c)->values = *static_cast<const Values*>(state);
  return ok;
}
EXPORT Status fmi2FreeFMUstate(void*, void** state) {
  delete static_cast<Values*>(*state);
  *state = nullptr;
  return ok;
}
EXPORT Status fmi2SerializedFMUstateSize(void*, void*, std::size_t* size) {
  *size = sizeof(Values);
  return ok;
}
EXPORT Status fmi2SerializeFMUstate(void*, void* state, char bytes[], std::size_t size) {
  if (size != sizeof(Values)) return error;
  std::memcpy(bytes, state, sizeof(Values));
  return ok;
}
EXPORT Status fmi2DeSerializeFMUstate(void*, const char bytes[], std::size_t size, void** state) {
  if (size != sizeof(Values)) return error;
  auto* v = new Values;
  std::memcpy(v, bytes, sizeof(Values));
  *state = v;
  return ok;
}
