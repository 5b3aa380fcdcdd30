#pragma once
// An FMU's shared library, opened with dlopen (RTLD_NOW | RTLD_LOCAL) and closed with the object. Symbols are looked
// up by name; missing ones are collected so that one error lists them all.
#include <string>
#include <vector>

namespace marops::fmi {

class Library {
 public:
  // Throws Error(config) naming the file and dlerror()'s reason.
  Library(const std::string& path, const std::string& fmu_file);
  ~Library();
  Library(const Library&) = delete;
  Library& operator=(const Library&) = delete;

  // Looks the symbol up; when absent, records its name and returns nullptr.
  template <class F>
  void bind(F& function, const char* name) {
    function = reinterpret_cast<F>(symbol(name));
  }
  // The getter and setter of each type: prefix + "Get" + type_names[i] into getters[i], prefix + "Set" + type_names[i]
  // into setters[i] (an empty name: neither).
  void bind_accessors(const std::string& prefix, const std::vector<std::string>& type_names, void* getters[],
                      void* setters[]);
  // Throws Error(config) listing every missing symbol (none: returns).
  void require_all() const;

 private:
  void* symbol(const char* name);
  void* handle_ = nullptr;
  std::string path_;
  std::string fmu_file_;
  std::vector<std::string> missing_;
};

// binaries/<platform>/<model_identifier>.so inside the extracted folder. Throws Error(config) when absent, listing the
// platforms the FMU has binaries for.
std::string binary_path(const std::string& folder, const std::string& platform, const std::string& model_identifier,
                        const std::string& fmu_file);

}  // namespace marops::fmi
