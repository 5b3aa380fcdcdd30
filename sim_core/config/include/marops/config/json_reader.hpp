#pragma once
// The one JSON reader of marops: a JSON value together with where it came from (a source: a file name, or the name of
// a message; and a JSON pointer inside it), so that every refusal names the source, the path, the value and what was
// expected:
//   scenarios/x.json: /components/2/parameters/m: expected a number, got string "heavy"
// Scenario files, parameter sets, sweep files, console profiles and the protocol decoder all read through it.
// BasicJsonReader is instantiated for nlohmann::json (keys sorted) and nlohmann::ordered_json (keys in the order
// written, where the order means something, e.g. the levels of a sweep factor).
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "marops/core/error.hpp"

namespace marops::config {

// What was wrong with a value, for callers that map refusals to codes of their own (the protocol's error codes).
enum class JsonProblem {
  syntax,        // not JSON at all
  missing,       // a required key is absent
  wrong_type,    // e.g. a string where a number is expected
  not_finite,    // a number that is infinite or NaN
  out_of_range,  // the right type, a refused value
  unknown_key,   // a key the format does not have
  invalid,       // any other rule of the format
};

// A configuration error (ErrorCategory::config) that also carries the problem and the JSON pointer of the value.
class JsonError : public Error {
 public:
  JsonError(JsonProblem problem, const std::string& message, std::string pointer)
      : Error(ErrorCategory::config, message), problem_(problem), pointer_(std::move(pointer)) {}
  JsonProblem problem() const noexcept { return problem_; }
  // The JSON pointer of the refused value ("" for the whole document); for a missing key, where the key belongs.
  const std::string& pointer() const noexcept { return pointer_; }

 private:
  JsonProblem problem_;
  std::string pointer_;
};

// A value as error messages show it: null, boolean true, number 3.5, string "x", an array, an object.
template <class Json>
std::string describe_json(const Json& value);

// Appends one reference token to a JSON pointer, escaped as RFC 6901 says ('~' -> "~0", '/' -> "~1").
std::string json_pointer_append(const std::string& pointer, const std::string& token);

template <class Json>
class BasicJsonReader {
 public:
  BasicJsonReader(const Json& value, std::string source, std::string pointer = {})
      : value_(&value), source_(std::move(source)), pointer_(std::move(pointer)) {}

  const Json& json() const { return *value_; }
  const std::string& source() const { return source_; }
  const std::string& pointer() const { return pointer_; }  // "" for the whole document
  std::string where() const { return source_ + ": " + (pointer_.empty() ? "/" : pointer_); }

  // Throws JsonError "<source>: <pointer>: <what>".
  [[noreturn]] void fail(const std::string& what, JsonProblem problem = JsonProblem::invalid) const;
  // Throws JsonError "<source>: <pointer>: expected <what>, got <the value>".
  [[noreturn]] void expected(const std::string& what, JsonProblem problem = JsonProblem::wrong_type) const;

  // Objects.
  bool has(const std::string& key) const;
  BasicJsonReader at(const std::string& key) const;                  // a required key
  std::optional<BasicJsonReader> find(const std::string& key) const;  // an optional key
  std::vector<std::pair<std::string, BasicJsonReader>> members() const;  // in the document's order
  // Refuses keys not in the list, naming the close valid ones (a typo must not be silently ignored).
  void allow_keys(std::initializer_list<const char*> allowed) const;
  void require_object() const;
  // Arrays.
  BasicJsonReader at(std::size_t index) const;
  std::vector<BasicJsonReader> elements() const;
  void require_array() const;
  std::size_t size() const;  // elements of an array, members of an object

  // Typed values; `what` is the expectation the message names.
  double number(const std::string& what = "a number") const;  // finite
  double positive(const std::string& what = "a positive number") const;
  double non_negative(const std::string& what = "a number >= 0") const;
  std::int64_t integer(const std::string& what = "an integer") const;
  std::uint64_t unsigned_integer(const std::string& what = "a non-negative integer") const;
  std::string string(const std::string& what = "a string") const;
  bool boolean(const std::string& what = "true or false") const;
  std::vector<std::string> strings(const std::string& what = "a string") const;  // an array of strings

 private:
  const Json* value_;
  std::string source_;
  std::string pointer_;
};

using JsonReader = BasicJsonReader<nlohmann::json>;
using OrderedJsonReader = BasicJsonReader<nlohmann::ordered_json>;

// The deepest nesting of arrays and objects any reader accepts (the document itself is level 1): nothing the project
// reads comes near it, and it bounds every recursion over a parsed value.
constexpr std::size_t max_json_depth = 128;

// Parses text; a syntax error is a JsonError (syntax) "<source>:<line>:<column>: invalid JSON: <parser message>";
// arrays and objects nested deeper than max_json_depth are refused before any value is built, a JsonError (invalid)
// "<source>: <pointer>: arrays and objects nested deeper than 128 levels" (pointer shortened in the message).
template <class Json = nlohmann::json>
Json parse_json(std::string_view text, const std::string& source);

// Reads and parses a file. Error(io) "<referenced_from>: cannot open '<path>'" when it cannot be read (referenced_from
// names what pointed at the file, empty for a file given directly); syntax errors as parse_json, the source the path.
template <class Json = nlohmann::json>
Json read_json_file(const std::string& path, const std::string& referenced_from = {});

}  // namespace marops::config
