#pragma once
// One number written as one field of text, read by one rule wherever a reader takes a single field (hull offsets,
// hydrodynamic databases, WAMIT output): the whole field must be consumed by std::strtod ("7", "-2.5", "1e-3" are
// numbers; "", "abc", "1.5x" are not), and the value must be finite and in the range of a double (no "inf", "nan",
// "1e400", nor an underflowing "1e-400"). The readers keep their own error messages; this only says yes or no.
#include <optional>
#include <string>

namespace marops {

// The finite number the whole of text spells; nullopt when it spells none by the rule above.
std::optional<double> parse_finite_number(const std::string& text);

}  // namespace marops
