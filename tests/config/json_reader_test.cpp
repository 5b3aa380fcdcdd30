// The one JSON reader: every refusal names the source, the JSON pointer, the value and what was expected.
#include "marops/config/json_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

namespace marops::config {

namespace {

using nlohmann::json;

template <class F>
JsonError error_of(F&& f) {
  try {
    f();
  } catch (const JsonError& e) {
    return e;
  }
  ADD_FAILURE() << "no JsonError";
  return JsonError(JsonProblem::invalid, "no error", "");
}

const json doc = json::parse(R"({"a": {"b": [1, "two", true, null, 2.5]}, "s": "x", "neg": -3, "obj": {}})");

}  // namespace

TEST(JsonReader, WrongTypeNamesSourcePathValueAndExpectation) {
  const JsonReader root(doc, "f.json");
  EXPECT_STREQ(error_of([&] { root.at("a").at("b").at(1).number(); }).what(),
               "f.json: /a/b/1: expected a number, got string \"two\"");
  EXPECT_STREQ(error_of([&] { root.at("a").at("b").at(0).string(); }).what(),
               "f.json: /a/b/0: expected a string, got number 1");
  EXPECT_STREQ(error_of([&] { root.at("a").at("b").at(3).boolean(); }).what(),
               "f.json: /a/b/3: expected true or false, got null");
  EXPECT_STREQ(error_of([&] { root.at("a").at("b").at(2).integer("a count"); }).what(),
               "f.json: /a/b/2: expected a count, got boolean true");
  EXPECT_STREQ(error_of([&] { root.at("s").require_array(); }).what(), "f.json: /s: expected an array, got string \"x\"");
  EXPECT_STREQ(error_of([&] { root.at("a").at("b").at("c"); }).what(), "f.json: /a/b: expected an object, got an array");
  EXPECT_STREQ(error_of([&] { root.at("obj").at(0); }).what(), "f.json: /obj: expected an array, got an object");
  EXPECT_EQ(error_of([&] { root.at("s").number(); }).problem(), JsonProblem::wrong_type);
  EXPECT_EQ(error_of([&] { root.at("s").number(); }).pointer(), "/s");
}

TEST(JsonReader, RangesAndFiniteness) {
  const JsonReader root(doc, "f.json");
  auto e = error_of([&] { root.at("neg").positive(); });
  EXPECT_STREQ(e.what(), "f.json: /neg: expected a positive number, got number -3");
  EXPECT_EQ(e.problem(), JsonProblem::out_of_range);
  EXPECT_STREQ(error_of([&] { root.at("neg").unsigned_integer(); }).what(),
               "f.json: /neg: expected a non-negative integer, got number -3");
  EXPECT_STREQ(error_of([&] { root.at("neg").non_negative("a number of seconds >= 0"); }).what(),
               "f.json: /neg: expected a number of seconds >= 0, got number -3");
  EXPECT_EQ(root.at("a").at("b").at(4).positive(), 2.5);
  const json inf = json::object({{"x", std::numeric_limits<double>::infinity()}});
  e = error_of([&] { JsonReader(inf, "m").at("x").number(); });
  EXPECT_STREQ(e.what(), "m: /x: expected a finite number, got number inf");
  EXPECT_EQ(e.problem(), JsonProblem::not_finite);
}

TEST(JsonReader, MissingAndUnknownKeys) {
  const JsonReader root(doc, "f.json");
  auto e = error_of([&] { root.at("nope"); });
  EXPECT_STREQ(e.what(), "f.json: /: missing required key \"nope\"");
  EXPECT_EQ(e.problem(), JsonProblem::missing);
  EXPECT_EQ(e.pointer(), "/nope");  // where the key belongs
  e = error_of([&] { root.allow_keys({"a", "s", "neg", "object"}); });
  EXPECT_STREQ(e.what(), "f.json: /obj: unknown key \"obj\" (did you mean: object, a, s?)");
  EXPECT_EQ(e.problem(), JsonProblem::unknown_key);
  EXPECT_FALSE(root.find("nope"));
  ASSERT_TRUE(root.find("s"));
  EXPECT_EQ(root.find("s")->string(), "x");
  EXPECT_STREQ(error_of([&] { root.at("a").at("b").at(9); }).what(), "f.json: /a/b: expected at least 10 elements, got 5");
}

TEST(JsonReader, PointerTokensAreEscaped) {
  const json d = json::parse(R"({"values": {"a/b~c": "v"}})");
  const auto members = JsonReader(d, "m").at("values").members();
  ASSERT_EQ(members.size(), 1u);
  EXPECT_EQ(members[0].first, "a/b~c");
  EXPECT_EQ(members[0].second.pointer(), "/values/a~1b~0c");  // RFC 6901
}

TEST(JsonReader, OrderedReaderKeepsTheWrittenOrder) {
  const auto d = parse_json<nlohmann::ordered_json>(R"({"z": 1, "a": 2, "m": 3})", "levels");
  std::string order;
  for (const auto& [key, value] : OrderedJsonReader(d, "levels").members()) order += key;
  EXPECT_EQ(order, "zam");
}

TEST(JsonReader, SyntaxErrorsGiveLineAndColumn) {
  const auto e = error_of([] { parse_json("{\n  \"a\": 1,\n  oops\n}", "t.json"); });
  EXPECT_EQ(e.problem(), JsonProblem::syntax);
  EXPECT_EQ(std::string(e.what()).rfind("t.json:3:3: invalid JSON: parse error", 0), 0u) << e.what();
}

TEST(JsonReader, UnreadableFileIsAnIoErrorNamingTheReference) {
  const std::string missing = (std::filesystem::temp_directory_path() / "marops_no_such_file.json").string();
  try {
    read_json_file(missing, "s.json: /components/0/parameter_set");
    FAIL();
  } catch (const JsonError&) {
    FAIL() << "a missing file is not a JSON error";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::io);
    EXPECT_EQ(std::string(e.what()), "s.json: /components/0/parameter_set: cannot open '" + missing + "'");
  }
}

}  // namespace marops::config

namespace marops::config {

TEST(JsonReader, NestingIsLimited) {
  const auto nested = [](std::size_t levels) { return std::string(levels, '[') + std::string(levels, ']'); };
  EXPECT_NO_THROW(parse_json(nested(max_json_depth), "ok.json"));
  const JsonError e = error_of([&] { parse_json(R"({"a": [1, {"b": )" + nested(max_json_depth) + "}]}", "f.json"); });
  EXPECT_EQ(e.problem(), JsonProblem::invalid);
  // The array at /a/1/b sits at level 4; the first refused one is 125 levels further in.
  std::string pointer = "/a/1/b";
  for (std::size_t i = 0; i < max_json_depth - 3; ++i) pointer += "/0";
  EXPECT_EQ(e.pointer(), pointer);
  EXPECT_NE(std::string(e.what()).find("f.json: /a/1/b/0/0"), std::string::npos) << e.what();
  const JsonError huge = error_of([&] { parse_json<nlohmann::ordered_json>(nested(100000), "huge.json"); });
  EXPECT_NE(std::string(huge.what()).find("nested deeper than 128 levels"), std::string::npos);
  // Syntax errors are still reported with line and column.
  EXPECT_NE(std::string(error_of([&] { parse_json("[1,\n 2,", "s.json"); }).what()).find("s.json:2:"), std::string::npos);
}

}  // namespace marops::config
