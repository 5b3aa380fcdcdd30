#pragma once
// A component's saved state as bytes, for fmi2SerializeFMUstate: the type name, the entries (name, kind, offset,
// count), then the reals (their 8 bytes each), integers, strings and opaque blobs, each list after its length; every
// number little-endian as the machine holds it (the FMU is linux64 only), a text or blob after its 64-bit length.
#include <cstdint>
#include <vector>

#include "marops/core/component.hpp"

namespace marops::fmi_export {

std::vector<char> state_bytes(const ComponentState& state);
// Throws Error(usage) for bytes that are not a whole state (truncated, or left over).
ComponentState state_from_bytes(const char* bytes, std::size_t size);

}  // namespace marops::fmi_export
