// The FMI 1.0 Co-Simulation FMUs the tests build (tests/fmi/CMakeLists.txt), from one source: Dahlquist1 exports
// every FMI 1.0 Co-Simulation function; Incomplete1 (MAROPS_TEST_FMU1_INCOMPLETE) lacks fmiSetString and fmiDoStep.
// The functions' C names are the model identifier (MAROPS_TEST_FMU_ID), an underscore and the standard's name. They
// are declared here from the signatures of the FMI 1.0 for Co-Simulation standard (fmiFunctions, fmiPlatformTypes).
//
// The model: x' = k x by forward Euler over each communication step h, x <- x + h k x, from x = x0 at
// fmiInitializeSlave; scheme 2 ("frozen") or the input hold keep x. steps counts the steps, odd tells whether that
// count is odd, summary is "<label>: <steps> steps". The FMU logs (whatever loggingOn says) at instantiation, at
// initialization ("<label>: x0 = .., k = .., from t = .. s" through the logger's format arguments, then a message of
// log_length characters when log_length > 0), on a step from the wrong time and at step fail_at_step (then doStep
// returns fmiError), and as its instance is freed.
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#define MAROPS_FMI1_JOIN(id, name) id##_##name
#define MAROPS_FMI1_NAME(id, name) MAROPS_FMI1_JOIN(id, name)
#define FMI1(name) MAROPS_FMI1_NAME(MAROPS_TEST_FMU_ID, name)
#define MAROPS_FMI1_QUOTE(id) #id
#define MAROPS_FMI1_TEXT(id) MAROPS_FMI1_QUOTE(id)
#define EXPORT extern "C" __attribute__((visibility("default")))

extern "C" {

// FMI 1.0 types: a status is an int (0 OK, 1 Warning, 2 Discard, 3 Error, 4 Fatal, 5 Pending), booleans are char.
using Status = int;
using ValueReference = unsigned int;
using Boolean = char;
using String = const char*;
using Logger = void (*)(void* instance, String name, Status, String category, String message, ...);
struct Callbacks {
  Logger logger;
  void* (*allocate)(std::size_t, std::size_t);
  void (*free)(void*);
  void (*step_finished)(void* instance, Status);
};
constexpr Status ok = 0, discard = 2, error = 3;

}  // extern "C"

namespace {

struct Values {
  double x = 0.0, x0 = 1.0, k = -1.0;
  int steps = 0, fail_at_step = 0, scheme = 1, log_length = 0;
  Boolean hold = 0;
  std::string label = "decay";
};

struct Instance {
  Values values;
  Callbacks callbacks{};
  std::string name;
  std::string summary;
  double time = 0.0;
};

Instance* of(void* c) { return static_cast<Instance*>(c); }

}  // namespace

EXPORT const char* FMI1(fmiGetTypesPlatform)() { return "standard32"; }
EXPORT const char* FMI1(fmiGetVersion)() { return "1.0"; }

EXPORT void* FMI1(fmiInstantiateSlave)(String name, String guid, String location, String mime_type, double, Boolean,
                                       Boolean, Callbacks callbacks, Boolean) {
  const std::string expected = std::string("{marops-test-") + MAROPS_FMI1_TEXT(MAROPS_TEST_FMU_ID) + "}";
  if (!guid || expected != guid || !mime_type || std::strcmp(mime_type, "application/x-fmu-sharedlibrary") != 0 ||
      !location || std::strncmp(location, "file:///", 8) != 0) {
    return nullptr;
  }
  auto* m = new Instance;
  m->callbacks = callbacks;
  m->name = name ? name : "";
  // Logged with the new instance before fmiInstantiateSlave has returned it.
  m->callbacks.logger(m, name, ok, "info", "instantiated from %s", location);
  return m;
}
EXPORT void FMI1(fmiFreeSlaveInstance)(void* c) {
  Instance* m = of(c);
  m->callbacks.logger(m, m->name.c_str(), ok, "info", "freed after %d steps", m->values.steps);
  delete m;
}
EXPORT Status FMI1(fmiSetDebugLogging)(void*, Boolean) { return ok; }
EXPORT Status FMI1(fmiInitializeSlave)(void* c, double start, Boolean, double) {
  Instance* m = of(c);
  Values& v = m->values;
  v.x = v.x0;
  m->time = start;
  m->callbacks.logger(m, m->name.c_str(), ok, "info", "%s: x0 = %g, k = %g, from t = %g s", v.label.c_str(), v.x0, v.k,
                      start);
  if (v.log_length > 0) m->callbacks.logger(m, m->name.c_str(), ok, "info", "%0*d", v.log_length, 7);
  return ok;
}
EXPORT Status FMI1(fmiTerminateSlave)(void*) { return ok; }
EXPORT Status FMI1(fmiResetSlave)(void* c) {
  of(c)->values = Values{};
  return ok;
}

EXPORT Status FMI1(fmiGetReal)(void* c, const ValueReference vr[], std::size_t n, double value[]) {
  const Values& v = of(c)->values;
  for (std::size_t i = 0; i < n; ++i) {
    if (vr[i] > 2) return error;
    value[i] = vr[i] == 0 ? v.x : vr[i] == 1 ? v.x0 : v.k;
  }
  return ok;
}
EXPORT Status FMI1(fmiSetReal)(void* c, const ValueReference vr[], std::size_t n, const double value[]) {
  Values& v = of(c)->values;
  for (std::size_t i = 0; i < n; ++i) {
    if (vr[i] == 1) v.x0 = value[i];
    else if (vr[i] == 2) v.k = value[i];
    else return error;
  }
  return ok;
}
EXPORT Status FMI1(fmiGetInteger)(void* c, const ValueReference vr[], std::size_t n, int value[]) {
  const Values& v = of(c)->values;
  const int* all[] = {&v.steps, &v.fail_at_step, &v.scheme, &v.log_length};
  for (std::size_t i = 0; i < n; ++i) {
    if (vr[i] > 3) return error;
    value[i] = *all[vr[i]];
  }
  return ok;
}
EXPORT Status FMI1(fmiSetInteger)(void* c, const ValueReference vr[], std::size_t n, const int value[]) {
  Values& v = of(c)->values;
  int* all[] = {nullptr, &v.fail_at_step, &v.scheme, &v.log_length};
  for (std::size_t i = 0; i < n; ++i) {
    if (vr[i] < 1 || vr[i] > 3) return error;
    *all[vr[i]] = value[i];
  }
  return ok;
}
EXPORT Status FMI1(fmiGetBoolean)(void* c, const ValueReference vr[], std::size_t n, Boolean value[]) {
  const Values& v = of(c)->values;
  for (std::size_t i = 0; i < n; ++i) {
    if (vr[i] > 1) return error;
    value[i] = vr[i] == 0 ? v.hold : static_cast<Boolean>(v.steps % 2);
  }
  return ok;
}
EXPORT Status FMI1(fmiSetBoolean)(void* c, const ValueReference vr[], std::size_t n, const Boolean value[]) {
  for (std::size_t i = 0; i < n; ++i) {
    if (vr[i] != 0) return error;
    of(c)->values.hold = value[i];
  }
  return ok;
}
EXPORT Status FMI1(fmiGetString)(void* c, const ValueReference vr[], std::size_t n, String value[]) {
  Instance* m = of(c);
  m->summary = m->values.label + ": " + std::to_string(m->values.steps) + " steps";
  for (std::size_t i = 0; i < n; ++i) {
    if (vr[i] > 1) return error;
    value[i] = vr[i] == 0 ? m->values.label.c_str() : m->summary.c_str();
  }
  return ok;
}
#ifndef MAROPS_TEST_FMU1_INCOMPLETE
EXPORT Status FMI1(fmiSetString)(void* c, const ValueReference vr[], std::size_t n, const String value[]) {
  for (std::size_t i = 0; i < n; ++i) {
    if (vr[i] != 0 || !value[i]) return error;
    of(c)->values.label = value[i];
  }
  return ok;
}

EXPORT Status FMI1(fmiDoStep)(void* c, double t, double h, Boolean) {
  Instance* m = of(c);
  Values& v = m->values;
  if (std::fabs(t - m->time) > 1e-9) {
    m->callbacks.logger(m, m->name.c_str(), error, "error", "a step from t = %g s, but the slave is at t = %g s", t,
                        m->time);
    return error;
  }
  ++v.steps;
  if (v.steps == v.fail_at_step) {
    m->callbacks.logger(m, m->name.c_str(), error, "error", "step %d fails (fail_at_step)", v.steps);
    return error;
  }
  if (v.scheme == 1 && !v.hold) v.x += h * v.k * v.x;
  m->time = t + h;
  return ok;
}
#endif
EXPORT Status FMI1(fmiCancelStep)(void*) { return error; }
EXPORT Status FMI1(fmiSetRealInputDerivatives)(void*, const ValueReference[], std::size_t n, const int[],
                                               const double[]) {
  return n == 0 ? ok : error;
}
EXPORT Status FMI1(fmiGetRealOutputDerivatives)(void*, const ValueReference[], std::size_t n, const int[], double[]) {
  return n == 0 ? ok : error;
}
// fmiGetStatus and its typed variants (fmiStatusKind: 0 doStep status, 1 pending status, 2 last successful time):
// this FMU runs synchronously and has no status to tell.
EXPORT Status FMI1(fmiGetStatus)(void*, int, Status*) { return discard; }
EXPORT Status FMI1(fmiGetRealStatus)(void*, int, double*) { return discard; }
EXPORT Status FMI1(fmiGetIntegerStatus)(void*, int, int*) { return discard; }
EXPORT Status FMI1(fmiGetBooleanStatus)(void*, int, Boolean*) { return discard; }
EXPORT Status FMI1(fmiGetStringStatus)(void*, int, String*) { return discard; }
