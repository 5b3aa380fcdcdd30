// Every validation error of an FMU, from malformed FMUs this test writes with libzip: the message names the file
// (and the line of modelDescription.xml) and says what was expected.
#include <fstream>

#include "fmu_zip_support.hpp"

namespace {

namespace fs = std::filesystem;
using fmu_test::import_error;
using fmu_test::write_zip;

// An FMI 2.0 Co-Simulation model description around the given ScalarVariable elements.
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

}  // namespace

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

TEST(FmuValidation, MalformedXmlNamesTheLine) {
  const std::string m = import_error(write_zip("bad_xml.fmu", {{"modelDescription.xml", "<?xml version=\"1.0\"?>\n<fmiModelDescription>\n<CoSimulation\n"}}));
  EXPECT_MESSAGE(m, "bad_xml.fmu: modelDescription.xml:");
  EXPECT_MESSAGE(m, "malformed XML");
}

TEST(FmuValidation, NoCoSimulationElement) {
  const std::string m = import_error(write_zip("me.fmu", {{"modelDescription.xml", md2(real_output, "<ModelExchange modelIdentifier=\"m\"/>")}}));
  EXPECT_MESSAGE(m, "modelDescription.xml:2: no CoSimulation element");
  EXPECT_MESSAGE(m, "this FMU has: ModelExchange");
}

TEST(FmuValidation, OtherFmiVersions) {
  EXPECT_MESSAGE(import_error(write_zip("v11.fmu", {{"modelDescription.xml", md2(real_output, "", "1.1")}})),
                 "expected fmiVersion 1.0, 2.0 or 3.x, got '1.1'");
  EXPECT_MESSAGE(import_error(write_zip("v4.fmu", {{"modelDescription.xml", md2(real_output, "", "4.0")}})),
                 "expected fmiVersion 1.0, 2.0 or 3.x, got '4.0'");
}

TEST(FmuValidation, NoBinaryForThisPlatformListsWhatTheFmuHas) {
  const std::string m = import_error(write_zip("windows.fmu", {{"modelDescription.xml", md2(real_output)},
                                                               {"binaries/win64/m.dll", "MZ"}}));
  EXPECT_MESSAGE(m, "no binary for this platform: expected binaries/linux64/m.so");
  EXPECT_MESSAGE(m, "win64 (m.dll)");
  EXPECT_MESSAGE(import_error(write_zip("source_only.fmu", {{"modelDescription.xml", md2(real_output)}})),
                 "no binaries/ folder");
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

TEST(FmuValidation, DuplicateNames) {
  const std::string m = import_error(write_zip("dup.fmu", {{"modelDescription.xml", md2(real_output +
      "    <ScalarVariable name=\"y\" valueReference=\"2\" causality=\"output\"><Real/></ScalarVariable>\n")}}));
  EXPECT_MESSAGE(m, "modelDescription.xml:6: variable name 'y' is used twice (first at line 5)");
}

TEST(FmuValidation, ValueReferencesClashingWithinAType) {
  // FMI 3: one value reference per variable.
  EXPECT_MESSAGE(import_error(write_zip("vr3.fmu", {{"modelDescription.xml", md3(
      "    <Float64 name=\"a\" valueReference=\"1\" causality=\"output\"/>\n"
      "    <Int32 name=\"b\" valueReference=\"1\" causality=\"output\"/>\n")}})),
      "modelDescription.xml:6: value reference 1 of 'b' is also that of 'a' (line 5)");
  // FMI 2: variables of one type sharing a reference are aliases, and at most one of them has a start value.
  EXPECT_MESSAGE(import_error(write_zip("vr2.fmu", {{"modelDescription.xml", md2(
      "    <ScalarVariable name=\"a\" valueReference=\"1\" causality=\"parameter\" variability=\"fixed\"><Real start=\"1\"/></ScalarVariable>\n"
      "    <ScalarVariable name=\"b\" valueReference=\"1\" causality=\"parameter\" variability=\"fixed\"><Real start=\"2\"/></ScalarVariable>\n")}})),
      "both have a start value; aliases may carry at most one");
}

TEST(FmuValidation, ForbiddenCausalityVariabilityInitial) {
  const auto error_of = [](const std::string& name, const std::string& variable) {
    return import_error(write_zip(name, {{"modelDescription.xml", md2(variable)}}));
  };
  EXPECT_MESSAGE(error_of("pc.fmu", "    <ScalarVariable name=\"p\" valueReference=\"1\" causality=\"parameter\" variability=\"continuous\"><Real start=\"1\"/></ScalarVariable>\n"),
                 "causality parameter with variability continuous is not allowed by the standard (expected variability fixed, tunable)");
  EXPECT_MESSAGE(error_of("ic.fmu", "    <ScalarVariable name=\"u\" valueReference=\"1\" causality=\"input\" initial=\"calculated\"><Real start=\"1\"/></ScalarVariable>\n"),
                 "initial 'calculated' is not allowed for causality input");
  EXPECT_MESSAGE(error_of("ci.fmu", "    <ScalarVariable name=\"n\" valueReference=\"1\" causality=\"output\" variability=\"continuous\"><Integer/></ScalarVariable>\n"),
                 "variability continuous is only for Real variables");
  EXPECT_MESSAGE(error_of("ns.fmu", "    <ScalarVariable name=\"p\" valueReference=\"1\" causality=\"parameter\" variability=\"fixed\"><Real/></ScalarVariable>\n"),
                 "initial exact (causality parameter) needs a start value");
  EXPECT_MESSAGE(error_of("cs.fmu", "    <ScalarVariable name=\"y\" valueReference=\"1\" causality=\"output\" initial=\"calculated\"><Real start=\"1\"/></ScalarVariable>\n"),
                 "initial calculated must not have a start value");
}

TEST(FmuValidation, StartOutsideItsOwnRange) {
  const std::string m = import_error(write_zip("range.fmu", {{"modelDescription.xml", md2(
      "    <ScalarVariable name=\"p\" valueReference=\"1\" causality=\"parameter\" variability=\"fixed\"><Real start=\"5\" min=\"0\" max=\"1\"/></ScalarVariable>\n")}}));
  EXPECT_MESSAGE(m, "modelDescription.xml:5: variable 'p': start 5 is outside its own range [0.000000, 1.000000]");
}

TEST(FmuValidation, EnumerationItemValuesMustBeIntegers) {
  // 1e300 does not fit the 64-bit integer an item's value is held in; the cast would be undefined behaviour.
  const std::string md = "<?xml version=\"1.0\"?>\n<fmiModelDescription fmiVersion=\"3.0\" modelName=\"m\" instantiationToken=\"{0}\">\n"
                         "  <CoSimulation modelIdentifier=\"m\"/>\n  <TypeDefinitions>\n    <EnumerationType name=\"E\">\n"
                         "      <Item name=\"a\" value=\"1e300\"/>\n    </EnumerationType>\n  </TypeDefinitions>\n"
                         "  <ModelVariables>\n    <Enumeration name=\"e\" valueReference=\"1\" causality=\"output\" declaredType=\"E\"/>\n"
                         "  </ModelVariables>\n</fmiModelDescription>\n";
  EXPECT_MESSAGE(import_error(write_zip("item.fmu", {{"modelDescription.xml", md}})),
                 "modelDescription.xml:6: attribute value: an enumeration item's value must be an integer, got '1e300'");
}

TEST(FmuValidation, ArrayDimensionsAreBounded) {
  // Each element becomes a variable of the component: a Dimension of 1e300 (not an integer a size holds) and two of
  // 2000 (4 million elements, over the model's bound of 10^6) are refused before anything is allocated.
  const auto array_of = [](const std::string& dimensions) {
    return import_error(write_zip("dims.fmu", {{"modelDescription.xml", md3(
        "    <Float64 name=\"a\" valueReference=\"1\" causality=\"output\">" + dimensions + "</Float64>\n")}}));
  };
  EXPECT_MESSAGE(array_of("<Dimension start=\"1e300\"/>"), "modelDescription.xml:5: a Dimension's start must be a positive integer");
  EXPECT_MESSAGE(array_of("<Dimension start=\"2000\"/><Dimension start=\"2000\"/>"),
                 "modelDescription.xml:5: variable 'a': more than 1000000 scalar variables in the model (array elements counted) are not supported");
}

TEST(FmuValidation, ClocksAreRefused) {
  const std::string m = import_error(write_zip("clock.fmu", {{"modelDescription.xml", md3(
      "    <Clock name=\"tick\" valueReference=\"1\" causality=\"input\" intervalVariability=\"constant\"/>\n")}}));
  EXPECT_MESSAGE(m, "modelDescription.xml:5: variable 'tick': FMI 3 clocks are not supported");
}

TEST(FmuValidation, EntriesLeavingTheFolderAreRefused) {
  const std::string m = import_error(write_zip("slip.fmu", {{"modelDescription.xml", md2(real_output)},
                                                            {"../outside.txt", "x"}}));
  EXPECT_MESSAGE(m, "entry '../outside.txt' would be written outside the FMU's folder");
}
