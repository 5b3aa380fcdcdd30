#pragma once
// What the FMI 1.0 and FMI 2.0 components have alike beyond StandardComponent: four scalar types, Real (double),
// Integer (int, 32 bits), Boolean (FMI 1.0: char; FMI 2.0: int) and String (const char*), each with a getter and a
// setter of one signature, int (*)(instance, const unsigned int refs[], size_t n, T values[]), named by a prefix of
// the standard ("fmi2Get" + "Real"; FMI 1.0: "<modelIdentifier>_fmiGet" + "Real"). The getters and setters convert
// through scratch buffers sized at import; an integer that does not fit 32 bits is refused when set.
#include <climits>
#include <string>
#include <utility>
#include <vector>

#include "standard_component.hpp"

namespace marops::fmi {

template <class Boolean, class InstantiateFn>
class ScalarComponent : public StandardComponent<char, InstantiateFn> {
 protected:
  ScalarComponent(FmuDescription fmu, std::string folder, LogSink log, const StandardNames<char>& names)
      : StandardComponent<char, InstantiateFn>(std::move(fmu), std::move(folder), std::move(log), names) {
    static const char* const types[] = {"Real", "Integer", "Boolean", "String"};
    for (int a = 0; a < accessor_count; ++a) {
      get_names_[a] = names.accessors + "Get" + types[a];
      set_names_[a] = names.accessors + "Set" + types[a];
      this->library_.bind(getters_[a], get_names_[a].c_str());
      this->library_.bind(setters_[a], set_names_[a].c_str());
    }
    ints_.resize(this->scratch_size());
    booleans_.resize(this->scratch_size());
    texts_.resize(this->scratch_size());
  }

  void read(FmiType, const std::uint32_t* refs, std::size_t n, double* values, std::size_t) override {
    get<double>(reals, refs, n, values);
  }
  void read(FmiType, const std::uint32_t* refs, std::size_t n, std::int64_t* values, std::size_t) override {
    get<int>(integers, refs, n, ints_.data());
    for (std::size_t i = 0; i < n; ++i) values[i] = ints_[i];
  }
  void read(FmiType, const std::uint32_t* refs, std::size_t n, bool* values, std::size_t) override {
    get<Boolean>(booleans, refs, n, booleans_.data());
    for (std::size_t i = 0; i < n; ++i) values[i] = booleans_[i] != 0;
  }
  void read(FmiType, const std::uint32_t* refs, std::size_t n, std::string* values, std::size_t) override {
    get<const char*>(strings, refs, n, texts_.data());
    for (std::size_t i = 0; i < n; ++i) values[i] = texts_[i] ? texts_[i] : "";
  }
  void write(FmiType, const std::uint32_t* refs, std::size_t n, const double* values, std::size_t) override {
    set<double>(reals, refs, n, values);
  }
  void write(FmiType, const std::uint32_t* refs, std::size_t n, const std::int64_t* values, std::size_t) override {
    for (std::size_t i = 0; i < n; ++i) {
      if (values[i] < INT_MIN || values[i] > INT_MAX) {
        this->fail(set_names_[integers] + ": " + std::to_string(values[i]) +
                   " does not fit the standard's Integer (32 bits)");
      }
      ints_[i] = static_cast<int>(values[i]);
    }
    set<int>(integers, refs, n, ints_.data());
  }
  void write(FmiType, const std::uint32_t* refs, std::size_t n, const bool* values, std::size_t) override {
    for (std::size_t i = 0; i < n; ++i) booleans_[i] = values[i] ? 1 : 0;
    set<Boolean>(booleans, refs, n, booleans_.data());
  }
  void write(FmiType, const std::uint32_t* refs, std::size_t n, const std::string* values, std::size_t) override {
    for (std::size_t i = 0; i < n; ++i) texts_[i] = values[i].c_str();
    set<const char*>(strings, refs, n, texts_.data());
  }

 private:
  enum Accessor { reals, integers, booleans, strings, accessor_count };
  template <class T>
  using GetFn = int (*)(void* instance, const unsigned int refs[], std::size_t n, T values[]);
  template <class T>
  using SetFn = int (*)(void* instance, const unsigned int refs[], std::size_t n, const T values[]);

  template <class T>
  void get(Accessor a, const std::uint32_t* refs, std::size_t n, T* values) {
    this->check(reinterpret_cast<GetFn<T>>(getters_[a])(this->instance_, refs, n, values), get_names_[a].c_str());
  }
  template <class T>
  void set(Accessor a, const std::uint32_t* refs, std::size_t n, const T* values) {
    this->check(reinterpret_cast<SetFn<T>>(setters_[a])(this->instance_, refs, n, values), set_names_[a].c_str());
  }

  std::string get_names_[accessor_count], set_names_[accessor_count];
  void* getters_[accessor_count] = {};
  void* setters_[accessor_count] = {};
  std::vector<int> ints_;
  std::vector<Boolean> booleans_;
  std::vector<const char*> texts_;
};

}  // namespace marops::fmi
