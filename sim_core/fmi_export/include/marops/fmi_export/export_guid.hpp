#pragma once
// The guid of an exported FMU: a hash of what makes it what it is (the component type, the parameter values written
// into it and the marops version), so that two exports of the same thing share a guid and any change gives another.
#include <string>
#include <utility>
#include <vector>

namespace marops::fmi_export {

// "{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}": two 64-bit FNV-1a hashes (of different offset bases) of the type, each
// name=value pair in the given order and the version, each field followed by a NUL byte.
std::string export_guid(const std::string& type_name, const std::vector<std::pair<std::string, std::string>>& parameters,
                        const std::string& version);

}  // namespace marops::fmi_export
