// Every validation error of an FMU, from malformed FMUs this test writes with libzip: the message names the file
// (and the line of modelDescription.xml) and says what was expected. The broken model descriptions are one table.
#include <fstream>

#include "fmu_zip_support.hpp"

namespace {

namespace fs = std::filesystem;
using fmu_test::import_error;
using fmu_test::write_zip;

// An FMI 2.0 Co-Simulation model description around the given ScalarVariable elements (line 5 is the first one's).
std::string md2(const std::string& variables, const std::string& interface = "<CoSimulation modelIdentifier=\"m\"/>",
                const std::string& version = "2.0") {
  return "<?xml version=\"1.0\"?>\n<fmiModelDescription fmiVersion=\"" + version +
         "\" modelName=\"m\" guid=\"{0}\">\n  " + interface + "\n  <ModelVariables>\n" + variables +
         "  </ModelVariables>\n</fmiModelDescription>\n";
}
std::string md3(const std::string& variables) {
  return "<?xml version=\"1.0\"?>\n<fmiModelDescription fmiVersion=\"3.0\" modelName=\"m\" instantiationToken=\"{0}\">\n"
         "  <CoSimulation modelIdentifier=\"m\"/>\n  <ModelVariables>\n" + variables +
         "  </ModelVariables>\n</fmiModelDescription>\n";
}
const std::string real_output = "    <ScalarVariable name=\"y\" valueReference=\"1\" causality=\"output\"><Real/></ScalarVariable>\n";

// An FMI 3.0 description with an enumeration type whose item value does not fit a 64-bit integer (line 6): the cast
// would be undefined behaviour.
const std::string huge_item =
    "<?xml version=\"1.0\"?>\n<fmiModelDescription fmiVersion=\"3.0\" modelName=\"m\" instantiationToken=\"{0}\">\n"
    "  <CoSimulation modelIdentifier=\"m\"/>\n  <TypeDefinitions>\n    <EnumerationType name=\"E\">\n"
    "      <Item name=\"a\" value=\"1e300\"/>\n    </EnumerationType>\n  </TypeDefinitions>\n"
    "  <ModelVariables>\n    <Enumeration name=\"e\" valueReference=\"1\" causality=\"output\" declaredType=\"E\"/>\n"
    "  </ModelVariables>\n</fmiModelDescription>\n";

// The broken FMUs: the file written, its modelDescription.xml, the parts of the message, other entries.
const std::vector<fmu_test::Refusal> refusals = {
    {"bad_xml.fmu", "<?xml version=\"1.0\"?>\n<fmiModelDescription>\n<CoSimulation\n",
     {"bad_xml.fmu: modelDescription.xml:", "malformed XML"}},
    {"me.fmu", md2(real_output, "<ModelExchange modelIdentifier=\"m\"/>"),
     {"modelDescription.xml:2: no CoSimulation element", "this FMU has: ModelExchange"}},
    {"v11.fmu", md2(real_output, "", "1.1"), {"expected fmiVersion 1.0, 2.0 or 3.x, got '1.1'"}},
    {"v4.fmu", md2(real_output, "", "4.0"), {"expected fmiVersion 1.0, 2.0 or 3.x, got '4.0'"}},
    // No binary for this platform: the platforms and files the FMU has are listed.
    {"windows.fmu", md2(real_output),
     {"no binary for this platform: expected binaries/linux64/m.so", "win64 (m.dll)"}, {{"binaries/win64/m.dll", "MZ"}}},
    {"source_only.fmu", md2(real_output), {"no binaries/ folder"}},
    {"dup.fmu", md2(real_output + "    <ScalarVariable name=\"y\" valueReference=\"2\" causality=\"output\"><Real/></ScalarVariable>\n"),
     {"modelDescription.xml:6: variable name 'y' is used twice (first at line 5)"}},
    // FMI 3: one value reference per variable.
    {"vr3.fmu", md3("    <Float64 name=\"a\" valueReference=\"1\" causality=\"output\"/>\n"
                    "    <Int32 name=\"b\" valueReference=\"1\" causality=\"output\"/>\n"),
     {"modelDescription.xml:6: value reference 1 of 'b' is also that of 'a' (line 5)"}},
    // FMI 2: variables of one type sharing a reference are aliases, and at most one of them has a start value.
    {"vr2.fmu", md2("    <ScalarVariable name=\"a\" valueReference=\"1\" causality=\"parameter\" variability=\"fixed\"><Real start=\"1\"/></ScalarVariable>\n"
                    "    <ScalarVariable name=\"b\" valueReference=\"1\" causality=\"parameter\" variability=\"fixed\"><Real start=\"2\"/></ScalarVariable>\n"),
     {"both have a start value; aliases may carry at most one"}},
    // Causality, variability and initial the standard forbids.
    {"pc.fmu", md2("    <ScalarVariable name=\"p\" valueReference=\"1\" causality=\"parameter\" variability=\"continuous\"><Real start=\"1\"/></ScalarVariable>\n"),
     {"causality parameter with variability continuous is not allowed by the standard (expected variability fixed, tunable)"}},
    {"ic.fmu", md2("    <ScalarVariable name=\"u\" valueReference=\"1\" causality=\"input\" initial=\"calculated\"><Real start=\"1\"/></ScalarVariable>\n"),
     {"initial 'calculated' is not allowed for causality input"}},
    {"ci.fmu", md2("    <ScalarVariable name=\"n\" valueReference=\"1\" causality=\"output\" variability=\"continuous\"><Integer/></ScalarVariable>\n"),
     {"variability continuous is only for Real variables"}},
    {"ns.fmu", md2("    <ScalarVariable name=\"p\" valueReference=\"1\" causality=\"parameter\" variability=\"fixed\"><Real/></ScalarVariable>\n"),
     {"initial exact (causality parameter) needs a start value"}},
    {"cs.fmu", md2("    <ScalarVariable name=\"y\" valueReference=\"1\" causality=\"output\" initial=\"calculated\"><Real start=\"1\"/></ScalarVariable>\n"),
     {"initial calculated must not have a start value"}},
    {"range.fmu", md2("    <ScalarVariable name=\"p\" valueReference=\"1\" causality=\"parameter\" variability=\"fixed\"><Real start=\"5\" min=\"0\" max=\"1\"/></ScalarVariable>\n"),
     {"modelDescription.xml:5: variable 'p': start 5 is outside its own range [0.000000, 1.000000]"}},
    {"item.fmu", huge_item,
     {"modelDescription.xml:6: attribute value: an enumeration item's value must be an integer, got '1e300'"}},
    // Each array element becomes a variable of the component: a Dimension of 1e300 (no size holds it) and two of 2000
    // (4 million elements, over the model's bound of 10^6) are refused before anything is allocated.
    {"dims_huge.fmu", md3("    <Float64 name=\"a\" valueReference=\"1\" causality=\"output\"><Dimension start=\"1e300\"/></Float64>\n"),
     {"modelDescription.xml:5: a Dimension's start must be a positive integer"}},
    {"dims_many.fmu", md3("    <Float64 name=\"a\" valueReference=\"1\" causality=\"output\"><Dimension start=\"2000\"/><Dimension start=\"2000\"/></Float64>\n"),
     {"modelDescription.xml:5: variable 'a': more than 1000000 scalar variables in the model (array elements counted) are not supported"}},
    {"clock.fmu", md3("    <Clock name=\"tick\" valueReference=\"1\" causality=\"input\" intervalVariability=\"constant\"/>\n"),
     {"modelDescription.xml:5: variable 'tick': FMI 3 clocks are not supported"}},
    {"slip.fmu", md2(real_output), {"entry '../outside.txt' would be written outside the FMU's folder"},
     {{"../outside.txt", "x"}}},
};

}  // namespace

TEST(FmuValidation, EveryBrokenDescriptionIsRefusedWithItsMessage) { fmu_test::expect_refusals(refusals); }

TEST(FmuValidation, NotAZip) {
  const fs::path path = fs::path(fmu_test::test_cache()) / "inputs" / "text.fmu";
  fs::create_directories(path.parent_path());
  std::ofstream(path) << "this is text, not an archive";
  const std::string m = import_error(path.string());
  EXPECT_MESSAGE(m, path.string() + ": not a zip archive");
  EXPECT_MESSAGE(m, "modelDescription.xml at its root");
}

TEST(FmuValidation, NoModelDescription) {
  const std::string m = import_error(write_zip("empty.fmu", {{"readme.txt", "hello"}}));
  EXPECT_MESSAGE(m, "empty.fmu: no modelDescription.xml at the root");
}

TEST(FmuValidation, MissingSymbolsAreListed) {
  // A shared library that is not an FMU: the C math library lacks every fmi2 function.
  std::string libm;
  for (const char* p : {"/lib/x86_64-linux-gnu/libm.so.6", "/usr/lib/x86_64-linux-gnu/libm.so.6", "/lib64/libm.so.6"}) {
    std::ifstream in(p, std::ios::binary);
    if (in) libm.assign(std::istreambuf_iterator<char>(in), {});
    if (!libm.empty()) break;
  }
  if (libm.empty()) GTEST_SKIP() << "no libm.so.6 found to stand in for a binary without FMI functions";
  const std::string m = import_error(write_zip("no_symbols.fmu", {{"modelDescription.xml", md2(real_output)},
                                                                  {"binaries/linux64/m.so", libm}}));
  EXPECT_MESSAGE(m, "lacks the functions fmi2Instantiate, fmi2FreeInstance");
  EXPECT_MESSAGE(m, "fmi2DoStep");
}
