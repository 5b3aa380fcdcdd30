// The standard's rules on one variable: for FMI 2 and 3, which variabilities and initial values a causality allows
// (FMI 2.0.4 section 2.2.7 and its table of causality x variability; FMI 3.0.1 section 2.4.7.4) and that a start value
// is given when the rules need one and absent when they forbid one; for FMI 1.0 (whose ScalarVariable attributes
// have no table of combinations), its own causalities and variabilities, continuous only for Real, a constant with
// its value as start, and no constant input; for all, that numeric start values lie within their own min/max.
#include <cmath>
#include <cstdlib>
#include <set>

#include "description.hpp"

namespace marops::fmi {

const char* to_string(FmiType t) {
  switch (t) {
    case FmiType::float64: return "Float64";
    case FmiType::float32: return "Float32";
    case FmiType::int8: return "Int8";
    case FmiType::uint8: return "UInt8";
    case FmiType::int16: return "Int16";
    case FmiType::uint16: return "UInt16";
    case FmiType::int32: return "Int32";
    case FmiType::uint32: return "UInt32";
    case FmiType::int64: return "Int64";
    case FmiType::uint64: return "UInt64";
    case FmiType::boolean: return "Boolean";
    case FmiType::string: return "String";
    case FmiType::binary: return "Binary";
    case FmiType::enumeration: return "Enumeration";
  }
  return "?";
}

VariableType core_type(FmiType t) {
  switch (t) {
    case FmiType::float64:
    case FmiType::float32: return VariableType::real;
    case FmiType::boolean: return VariableType::boolean;
    case FmiType::string:
    case FmiType::binary: return VariableType::string;
    default: return VariableType::integer;
  }
}

namespace {

using Names = std::set<std::string>;

std::string listed(const Names& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

// Variabilities allowed per causality.
Names variabilities(const std::string& causality) {
  if (causality == "parameter" || causality == "calculatedParameter" || causality == "structuralParameter") {
    return {"fixed", "tunable"};
  }
  if (causality == "input") return {"discrete", "continuous"};
  if (causality == "output") return {"constant", "discrete", "continuous"};
  if (causality == "independent") return {"continuous"};
  return {"constant", "fixed", "tunable", "discrete", "continuous"};  // local
}

// The initial values allowed for a causality and variability ("" : the attribute absent is allowed).
Names initials(const std::string& causality, const std::string& variability, int version) {
  if (causality == "independent") return {""};
  if (variability == "constant") return {"", "exact"};
  if (causality == "parameter" || causality == "structuralParameter") return {"", "exact"};
  if (causality == "calculatedParameter") return {"", "approx", "calculated"};
  if (causality == "input") return version == 2 ? Names{""} : Names{"", "exact"};
  if (causality == "local" && (variability == "fixed" || variability == "tunable")) return {"", "approx", "calculated"};
  return {"", "exact", "approx", "calculated"};
}

// The initial value the standard assumes when the attribute is absent.
std::string default_initial(const std::string& causality, const std::string& variability) {
  if (causality == "independent") return "";
  if (variability == "constant" || causality == "parameter" || causality == "structuralParameter" ||
      causality == "input") {
    return "exact";
  }
  return "calculated";
}

bool numeric(FmiType t) { return t != FmiType::string && t != FmiType::binary && t != FmiType::boolean; }

// The causality, variability and initial rules of FMI 2 and 3.
std::string combination_problem(const FmiVariable& v, int version) {
  static const Names causalities2 = {"parameter", "calculatedParameter", "input", "output", "local", "independent"};
  Names causalities = causalities2;
  if (version == 3) causalities.insert("structuralParameter");
  if (!causalities.count(v.causality)) return "causality '" + v.causality + "' is not one of " + listed(causalities);
  static const Names all_variabilities = {"constant", "fixed", "tunable", "discrete", "continuous"};
  if (!all_variabilities.count(v.variability)) {
    return "variability '" + v.variability + "' is not one of " + listed(all_variabilities);
  }
  const Names allowed = variabilities(v.causality);
  if (!allowed.count(v.variability)) {
    return "causality " + v.causality + " with variability " + v.variability +
           " is not allowed by the standard (expected variability " + listed(allowed) + ")";
  }
  if (v.variability == "continuous" && v.type != FmiType::float64 && v.type != FmiType::float32) {
    return "variability continuous is only for " + std::string(version == 2 ? "Real" : "Float32/Float64") +
           " variables (this one is " + to_string(v.type) + "); expected discrete";
  }
  const Names allowed_initial = initials(v.causality, v.variability, version);
  if (!allowed_initial.count(v.initial)) {
    Names shown;
    for (const auto& i : allowed_initial) shown.insert(i.empty() ? "(absent)" : i);
    return "initial '" + v.initial + "' is not allowed for causality " + v.causality + " and variability " +
           v.variability + " (expected " + listed(shown) + ")";
  }
  const std::string initial = v.initial.empty() ? default_initial(v.causality, v.variability) : v.initial;
  if (v.causality == "independent" && !v.start.empty()) return "the independent variable must not have a start value";
  if (initial == "calculated" && !v.start.empty()) return "initial calculated must not have a start value";
  if ((initial == "exact" || initial == "approx") && v.start.empty() && v.type != FmiType::string &&
      v.type != FmiType::binary) {
    return "initial " + initial + " (causality " + v.causality + ") needs a start value";
  }
  return "";
}

// The rules on values, alike in every standard: min <= max, start values that parse and lie within min/max.
std::string value_problem(const FmiVariable& v) {
  if (v.min && v.max && *v.min > *v.max) return "min is greater than max";
  for (std::size_t i = 0; i < v.start.size(); ++i) {
    const std::string& s = v.start[i];
    const std::string element = v.count > 1 ? " (element " + std::to_string(i + 1) + ")" : "";
    if (v.type == FmiType::boolean) {
      if (s != "true" && s != "false" && s != "1" && s != "0") return "start '" + s + "'" + element + ": expected true or false";
      continue;
    }
    if (!numeric(v.type)) continue;
    char* end = nullptr;
    const double x = std::strtod(s.c_str(), &end);
    if (*end != '\0' || !std::isfinite(x)) return "start '" + s + "'" + element + ": expected a finite number";
    if ((v.min && x < *v.min) || (v.max && x > *v.max)) {
      return "start " + s + element + " is outside its own range [" + (v.min ? std::to_string(*v.min) : "-inf") + ", " +
             (v.max ? std::to_string(*v.max) : "inf") + "]";
    }
  }
  return "";
}

}  // namespace

std::string check_variable(const FmiVariable& v, int version) {
  if (version != 1) {
    const std::string problem = combination_problem(v, version);
    if (!problem.empty()) return problem;
  }
  return value_problem(v);
}

std::string fmi1_combination_problem(const std::string& causality, const std::string& variability, FmiType type,
                                     bool has_start) {
  static const Names causalities = {"input", "output", "internal", "none"};
  static const Names variabilities1 = {"constant", "parameter", "discrete", "continuous"};
  if (!causalities.count(causality)) {
    return "causality '" + causality + "' is not one of FMI 1.0's " + listed(causalities) +
           (causality == "parameter" || causality == "local" ? " (an FMI 2 term: FMI 1.0 has variability parameter "
                                                                "and causality internal)" : "");
  }
  if (!variabilities1.count(variability)) {
    return "variability '" + variability + "' is not one of FMI 1.0's " + listed(variabilities1);
  }
  if (variability == "continuous" && type != FmiType::float64) {
    return std::string("variability continuous is only for Real variables (this one is ") + to_string(type) +
           "); expected discrete";
  }
  if (causality == "input" && variability == "constant") {
    return "causality input with variability constant is not allowed (an input that never changes: expected "
           "variability parameter, discrete or continuous)";
  }
  if (variability == "constant" && !has_start) return "a constant needs a start value (its value)";
  return "";
}

}  // namespace marops::fmi
