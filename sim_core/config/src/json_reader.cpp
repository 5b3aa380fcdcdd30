#include "marops/config/json_reader.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "marops/core/suggest.hpp"

namespace marops::config {

template <class Json>
std::string describe_json(const Json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return std::string("boolean ") + (v.template get<bool>() ? "true" : "false");
  if (v.is_number_float() && !std::isfinite(v.template get<double>())) {
    const double x = v.template get<double>();
    return std::string("number ") + (std::isnan(x) ? "nan" : (x > 0 ? "inf" : "-inf"));
  }
  if (v.is_number()) return "number " + v.dump();
  if (v.is_string()) return "string " + v.dump();
  if (v.is_array()) return "an array";
  return "an object";
}

std::string json_pointer_append(const std::string& pointer, const std::string& token) {
  std::string out = pointer + "/";
  for (const char c : token) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

template <class Json>
void BasicJsonReader<Json>::fail(const std::string& what, JsonProblem problem) const {
  throw JsonError(problem, where() + ": " + what, pointer_);
}

template <class Json>
void BasicJsonReader<Json>::expected(const std::string& what, JsonProblem problem) const {
  fail("expected " + what + ", got " + describe_json(*value_), problem);
}

template <class Json>
void BasicJsonReader<Json>::require_object() const {
  if (!value_->is_object()) expected("an object");
}

template <class Json>
void BasicJsonReader<Json>::require_array() const {
  if (!value_->is_array()) expected("an array");
}

template <class Json>
bool BasicJsonReader<Json>::has(const std::string& key) const {
  return value_->is_object() && value_->contains(key);
}

template <class Json>
BasicJsonReader<Json> BasicJsonReader<Json>::at(const std::string& key) const {
  require_object();
  const auto it = value_->find(key);
  if (it == value_->end()) {
    // The message names the object that lacks the key; the pointer is where the key belongs.
    throw JsonError(JsonProblem::missing, where() + ": missing required key \"" + key + "\"", json_pointer_append(pointer_, key));
  }
  return BasicJsonReader(*it, source_, json_pointer_append(pointer_, key));
}

template <class Json>
std::optional<BasicJsonReader<Json>> BasicJsonReader<Json>::find(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return at(key);
}

template <class Json>
std::vector<std::pair<std::string, BasicJsonReader<Json>>> BasicJsonReader<Json>::members() const {
  require_object();
  std::vector<std::pair<std::string, BasicJsonReader>> out;
  for (auto it = value_->begin(); it != value_->end(); ++it) {
    out.emplace_back(it.key(), BasicJsonReader(*it, source_, json_pointer_append(pointer_, it.key())));
  }
  return out;
}

template <class Json>
void BasicJsonReader<Json>::allow_keys(std::initializer_list<const char*> allowed) const {
  require_object();
  for (auto it = value_->begin(); it != value_->end(); ++it) {
    bool ok = false;
    for (const char* a : allowed) ok = ok || it.key() == a;
    if (ok) continue;
    const auto close = closest_names(it.key(), std::vector<std::string>(allowed.begin(), allowed.end()));
    std::string hint;
    for (std::size_t i = 0; i < close.size(); ++i) hint += (i ? ", " : "") + close[i];
    BasicJsonReader(*it, source_, json_pointer_append(pointer_, it.key()))
        .fail("unknown key \"" + it.key() + "\"" + (hint.empty() ? "" : " (did you mean: " + hint + "?)"),
              JsonProblem::unknown_key);
  }
}

template <class Json>
BasicJsonReader<Json> BasicJsonReader<Json>::at(std::size_t index) const {
  require_array();
  if (index >= value_->size()) {
    fail("expected at least " + std::to_string(index + 1) + " elements, got " + std::to_string(value_->size()),
         JsonProblem::missing);
  }
  return BasicJsonReader((*value_)[index], source_, pointer_ + "/" + std::to_string(index));
}

template <class Json>
std::vector<BasicJsonReader<Json>> BasicJsonReader<Json>::elements() const {
  require_array();
  std::vector<BasicJsonReader> out;
  for (std::size_t i = 0; i < value_->size(); ++i) out.push_back(at(i));
  return out;
}

template <class Json>
std::size_t BasicJsonReader<Json>::size() const {
  return value_->is_array() || value_->is_object() ? value_->size() : 0;
}

template <class Json>
double BasicJsonReader<Json>::number(const std::string& what) const {
  if (!value_->is_number()) expected(what);
  const double v = value_->template get<double>();
  if (!std::isfinite(v)) expected("a finite number", JsonProblem::not_finite);
  return v;
}

template <class Json>
double BasicJsonReader<Json>::positive(const std::string& what) const {
  const double v = number(what);
  if (!(v > 0)) expected(what, JsonProblem::out_of_range);
  return v;
}

template <class Json>
double BasicJsonReader<Json>::non_negative(const std::string& what) const {
  const double v = number(what);
  if (v < 0) expected(what, JsonProblem::out_of_range);
  return v;
}

template <class Json>
std::int64_t BasicJsonReader<Json>::integer(const std::string& what) const {
  if (!value_->is_number_integer()) expected(what);
  return value_->template get<std::int64_t>();
}

template <class Json>
std::uint64_t BasicJsonReader<Json>::unsigned_integer(const std::string& what) const {
  if (!value_->is_number_integer()) expected(what);
  if (value_->is_number_unsigned()) return value_->template get<std::uint64_t>();
  if (value_->template get<std::int64_t>() < 0) expected(what, JsonProblem::out_of_range);
  return value_->template get<std::uint64_t>();
}

template <class Json>
std::string BasicJsonReader<Json>::string(const std::string& what) const {
  if (!value_->is_string()) expected(what);
  return value_->template get<std::string>();
}

template <class Json>
bool BasicJsonReader<Json>::boolean(const std::string& what) const {
  if (!value_->is_boolean()) expected(what);
  return value_->template get<bool>();
}

template <class Json>
std::vector<std::string> BasicJsonReader<Json>::strings(const std::string& what) const {
  std::vector<std::string> out;
  for (const auto& e : elements()) out.push_back(e.string(what));
  return out;
}

namespace {
// A SAX pass over the text that builds nothing and stops at the first array or object nested deeper than
// max_json_depth, keeping the JSON pointer of where it is (nlohmann's parser itself is iterative; what recurses is
// the work on the value afterwards: copies, comparisons, dumps, the resolution of extends).
class DepthCheck : public nlohmann::json_sax<nlohmann::json> {
 public:
  // The pointer of the refused array or object, if one was too deep.
  std::optional<std::string> too_deep;

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return open(false); }
  bool key(string_t& k) override {
    frames_.back().key = k;
    return true;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(true); }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override {
    return false;  // the real parse reports it, with line and column
  }

 private:
  struct Frame {
    bool array = false;
    std::size_t index = 0;
    std::string key;
  };
  std::string segment(const Frame& f) const { return f.array ? std::to_string(f.index) : f.key; }
  bool value() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
    return true;
  }
  bool open(bool array) {
    if (frames_.size() >= max_json_depth) {
      std::string pointer;
      for (const auto& f : frames_) pointer = json_pointer_append(pointer, segment(f));
      too_deep = pointer;
      return false;
    }
    frames_.push_back(Frame{array, 0, {}});
    return true;
  }
  bool close() {
    frames_.pop_back();
    return value();
  }
  std::vector<Frame> frames_;
};
}  // namespace

template <class Json>
Json parse_json(std::string_view text, const std::string& source) {
  DepthCheck depth;
  nlohmann::json::sax_parse(text.begin(), text.end(), &depth, nlohmann::json::input_format_t::json, false);
  if (depth.too_deep) {
    std::string shown = *depth.too_deep;
    if (shown.size() > 120) shown = shown.substr(0, 120) + "...";
    throw JsonError(JsonProblem::invalid,
                    source + ": " + shown + ": arrays and objects nested deeper than " + std::to_string(max_json_depth) +
                        " levels",
                    *depth.too_deep);
  }
  try {
    return Json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is the 1-based offset of the error; report line and column.
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    const std::string what = e.what();
    const auto pos = what.find("parse error");
    throw JsonError(JsonProblem::syntax,
                    source + ":" + std::to_string(line) + ":" + std::to_string(column) + ": invalid JSON: " +
                        (pos == std::string::npos ? what : what.substr(pos)),
                    "");
  } catch (const nlohmann::json::exception& e) {
    throw JsonError(JsonProblem::syntax, source + ": invalid JSON: " + e.what(), "");
  }
}

template <class Json>
Json read_json_file(const std::string& path, const std::string& referenced_from) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw Error(ErrorCategory::io,
                (referenced_from.empty() ? std::string() : referenced_from + ": ") + "cannot open '" + path + "'");
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_json<Json>(buffer.str(), path);
}

template std::string describe_json(const nlohmann::json&);
template std::string describe_json(const nlohmann::ordered_json&);
template class BasicJsonReader<nlohmann::json>;
template class BasicJsonReader<nlohmann::ordered_json>;
template nlohmann::json parse_json(std::string_view, const std::string&);
template nlohmann::ordered_json parse_json(std::string_view, const std::string&);
template nlohmann::json read_json_file(const std::string&, const std::string&);
template nlohmann::ordered_json read_json_file(const std::string&, const std::string&);

}  // namespace marops::config
