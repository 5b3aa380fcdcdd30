// An FMI 3.0 Co-Simulation FMU behind the core's Component interface. Numeric types pass through a scratch buffer
// of the FMU's own type; binaries pass as hex text (two lower-case digits per byte, as modelDescription.xml writes
// their start values).
#include <cstdint>
#include <cstdio>
#include <limits>

#include "fmi3_api.hpp"
#include "fmi_components.hpp"
#include "standard_component.hpp"

namespace marops::fmi {

const char* v3::status_name(int status) {
  static const char* names[] = {"fmi3OK", "fmi3Warning", "fmi3Discard", "fmi3Error", "fmi3Fatal"};
  return status >= 0 && status <= 4 ? names[status] : "an unknown fmi3Status";
}

namespace {

void log_message(v3::Environment env, int status, v3::String category, v3::String message) {
  static_cast<FmuComponent*>(env)->log(status, category, message);
}

constexpr int type_count = static_cast<int>(FmiType::enumeration) + 1;

std::string hex(const std::uint8_t* bytes, std::size_t n) {
  static const char digits[] = "0123456789abcdef";
  std::string out(2 * n, '0');
  for (std::size_t i = 0; i < n; ++i) {
    out[2 * i] = digits[bytes[i] >> 4];
    out[2 * i + 1] = digits[bytes[i] & 15];
  }
  return out;
}

// Calls f with a value of the C++ type that carries the FMI 3 integer type t (Int64 and Enumeration: std::int64_t).
template <class F>
void with_integer_type(FmiType t, F&& f) {
  switch (t) {
    case FmiType::int8: return f(std::int8_t{});
    case FmiType::uint8: return f(std::uint8_t{});
    case FmiType::int16: return f(std::int16_t{});
    case FmiType::uint16: return f(std::uint16_t{});
    case FmiType::int32: return f(std::int32_t{});
    case FmiType::uint32: return f(std::uint32_t{});
    case FmiType::uint64: return f(std::uint64_t{});
    default: return f(std::int64_t{});
  }
}

// The name of type t in the getter's and setter's names (Enumeration: Int64; Binary: none, it has its own calls).
std::string accessor_name(int t) {
  if (t == static_cast<int>(FmiType::binary)) return "";
  return t == static_cast<int>(FmiType::enumeration) ? "Int64" : to_string(static_cast<FmiType>(t));
}

const StandardNames<std::uint8_t> fmi3_names{
    "x86_64-linux", "fmi3InstantiateCoSimulation", "fmi3ExitInitializationMode", "fmi3Terminate",
    {"fmi3FreeInstance", "fmi3GetFMUState", "fmi3SetFMUState", "fmi3FreeFMUState", "fmi3SerializedFMUStateSize",
     "fmi3SerializeFMUState", "fmi3DeserializeFMUState"},
    &v3::status_name, "fmi3"};

class Fmi3Component final : public StandardComponent<std::uint8_t, v3::InstantiateFn> {
 public:
  Fmi3Component(FmuDescription fmu, std::string folder, LogSink log)
      : StandardComponent(std::move(fmu), std::move(folder), std::move(log), fmi3_names) {
    library_.bind(enter_initialization_, "fmi3EnterInitializationMode");
    library_.bind(do_step_, "fmi3DoStep");
    std::vector<std::string> types;
    for (int t = 0; t < type_count; ++t) types.push_back(accessor_name(t));
    library_.bind_accessors(fmi3_names.accessors, types, getters_, setters_);
    library_.bind(get_binary_, "fmi3GetBinary");
    library_.bind(set_binary_, "fmi3SetBinary");
    library_.require_all();
    raw_.resize(scratch_size());
    texts_.resize(scratch_size());
    sizes_.resize(scratch_size());
    binaries_.resize(scratch_size());
  }

 protected:
  void fmu_instantiate(const std::string& resources, double start, double stop, bool stop_defined,
                       double tolerance) override {
    resource_path_ = resources + "/";
    instance_ = instantiate_(instance().c_str(), fmu().token.c_str(), resource_path_.c_str(), false, false, false, false,
                             nullptr, 0, static_cast<FmuComponent*>(this), &log_message, nullptr);
    if (!instance_) fail("fmi3InstantiateCoSimulation returned no instance");
    check(enter_initialization_(instance_, true, tolerance, start, stop_defined, stop), "fmi3EnterInitializationMode");
  }
  void fmu_step(double t, double dt) override {
    bool event_needed = false, terminate = false, early_return = false;
    double last = t;
    check(do_step_(instance_, t, dt, true, &event_needed, &terminate, &early_return, &last), "fmi3DoStep");
    if (terminate) fail("fmi3DoStep from t = " + seconds_text(t) + " s asked to terminate the simulation (the model has ended)");
    if (early_return) fail("fmi3DoStep returned early at t = " + seconds_text(last) + " s (not requested)");
  }

  void read(FmiType t, const std::uint32_t* refs, std::size_t nr, double* values, std::size_t n) override {
    if (t == FmiType::float64) return call_get<double>(t, refs, nr, values, n);
    float* buffer = reinterpret_cast<float*>(raw_.data());
    call_get<float>(t, refs, nr, buffer, n);
    for (std::size_t i = 0; i < n; ++i) values[i] = buffer[i];
  }
  void read(FmiType t, const std::uint32_t* refs, std::size_t nr, std::int64_t* values, std::size_t n) override {
    with_integer_type(t, [&](auto tag) { get_integers<decltype(tag)>(t, refs, nr, values, n); });
  }
  void read(FmiType t, const std::uint32_t* refs, std::size_t nr, bool* values, std::size_t n) override {
    call_get<bool>(t, refs, nr, values, n);
  }
  void read(FmiType t, const std::uint32_t* refs, std::size_t nr, std::string* values, std::size_t n) override {
    if (t == FmiType::string) {
      call_get<v3::String>(t, refs, nr, texts_.data(), n);
      for (std::size_t i = 0; i < n; ++i) values[i] = texts_[i] ? texts_[i] : "";
      return;
    }
    check(get_binary_(instance_, refs, nr, sizes_.data(), binaries_.data(), n), "fmi3GetBinary");
    for (std::size_t i = 0; i < n; ++i) values[i] = hex(binaries_[i], sizes_[i]);
  }
  void write(FmiType t, const std::uint32_t* refs, std::size_t nr, const double* values, std::size_t n) override {
    if (t == FmiType::float64) return call_set<double>(t, refs, nr, values, n);
    float* buffer = reinterpret_cast<float*>(raw_.data());
    for (std::size_t i = 0; i < n; ++i) buffer[i] = static_cast<float>(values[i]);
    call_set<float>(t, refs, nr, buffer, n);
  }
  void write(FmiType t, const std::uint32_t* refs, std::size_t nr, const std::int64_t* values, std::size_t n) override {
    with_integer_type(t, [&](auto tag) { set_integers<decltype(tag)>(t, refs, nr, values, n); });
  }
  void write(FmiType t, const std::uint32_t* refs, std::size_t nr, const bool* values, std::size_t n) override {
    call_set<bool>(t, refs, nr, values, n);
  }
  void write(FmiType t, const std::uint32_t* refs, std::size_t nr, const std::string* values, std::size_t n) override {
    if (t == FmiType::string) {
      for (std::size_t i = 0; i < n; ++i) texts_[i] = values[i].c_str();
      return call_set<v3::String>(t, refs, nr, texts_.data(), n);
    }
    std::vector<std::vector<std::uint8_t>> bytes(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::string& h = values[i];
      if (h.size() % 2 != 0 || h.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos) {
        fail("fmi3SetBinary: expected hex text (two digits per byte), got '" + h + "'");
      }
      for (std::size_t k = 0; k < h.size(); k += 2) bytes[i].push_back(static_cast<std::uint8_t>(std::stoi(h.substr(k, 2), nullptr, 16)));
      sizes_[i] = bytes[i].size();
      binaries_[i] = bytes[i].data();
    }
    check(set_binary_(instance_, refs, nr, sizes_.data(), binaries_.data(), n), "fmi3SetBinary");
  }

 private:
  template <class T>
  void call_get(FmiType t, const std::uint32_t* refs, std::size_t nr, T* values, std::size_t n) {
    const auto get = reinterpret_cast<v3::GetFn<T>>(getters_[static_cast<int>(t)]);
    check(get(instance_, refs, nr, values, n), "fmi3Get<type>");
  }
  template <class T>
  void call_set(FmiType t, const std::uint32_t* refs, std::size_t nr, const T* values, std::size_t n) {
    const auto set = reinterpret_cast<v3::SetFn<T>>(setters_[static_cast<int>(t)]);
    check(set(instance_, refs, nr, values, n), "fmi3Set<type>");
  }
  template <class T>
  void get_integers(FmiType t, const std::uint32_t* refs, std::size_t nr, std::int64_t* values, std::size_t n) {
    if constexpr (std::is_same_v<T, std::int64_t>) return call_get<T>(t, refs, nr, values, n);
    T* buffer = reinterpret_cast<T*>(raw_.data());
    call_get<T>(t, refs, nr, buffer, n);
    for (std::size_t i = 0; i < n; ++i) {
      if constexpr (std::is_same_v<T, std::uint64_t>) {
        if (buffer[i] > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
          fail("fmi3GetUInt64: " + std::to_string(buffer[i]) + " is above 2^63-1, the largest integer marops carries");
        }
      }
      values[i] = static_cast<std::int64_t>(buffer[i]);
    }
  }
  template <class T>
  void set_integers(FmiType t, const std::uint32_t* refs, std::size_t nr, const std::int64_t* values, std::size_t n) {
    if constexpr (std::is_same_v<T, std::int64_t>) return call_set<T>(t, refs, nr, values, n);
    T* buffer = reinterpret_cast<T*>(raw_.data());
    for (std::size_t i = 0; i < n; ++i) {
      const bool below = values[i] < 0 && !std::is_signed_v<T>;
      const bool above = values[i] > 0 && static_cast<std::uint64_t>(values[i]) > std::numeric_limits<T>::max();
      if (below || above || (std::is_signed_v<T> && values[i] < static_cast<std::int64_t>(std::numeric_limits<T>::min()))) {
        fail(std::string("fmi3Set") + to_string(t) + ": " + std::to_string(values[i]) + " is outside the range of " +
             to_string(t));
      }
      buffer[i] = static_cast<T>(values[i]);
    }
    call_set<T>(t, refs, nr, buffer, n);
  }

  v3::EnterInitializationFn enter_initialization_ = nullptr;
  v3::DoStepFn do_step_ = nullptr;
  void* getters_[type_count] = {};
  void* setters_[type_count] = {};
  v3::GetBinaryFn get_binary_ = nullptr;
  v3::SetBinaryFn set_binary_ = nullptr;
  std::string resource_path_;
  std::vector<std::uint64_t> raw_;  // 8 bytes per value: any numeric type's scratch
  std::vector<v3::String> texts_;
  std::vector<std::size_t> sizes_;
  std::vector<v3::Binary> binaries_;
};

}  // namespace

std::unique_ptr<Component> make_fmi3_component(FmuDescription fmu, const std::string& folder, LogSink log) {
  return std::make_unique<Fmi3Component>(std::move(fmu), folder, std::move(log));
}

}  // namespace marops::fmi
