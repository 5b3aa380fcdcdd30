// The validation of FMI 1.0 FMUs: a Model Exchange FMU (no Co-Simulation implementation), no model identifier, the
// binary's missing functions (named with their prefix), causality and variability FMI 1.0 does not allow, negated
// aliases of non-numbers, start values outside their own range (the variable's or its declared type's). The FMUs are
// written by the test from one table, but the one with missing functions (Incomplete1, built with the tests).
#include "fmu_isolation_support.hpp"
#include "fmu_zip_support.hpp"

namespace {

using fmu_test::import_error;

const std::string standalone = "<Implementation><CoSimulation_StandAlone><Capabilities/></CoSimulation_StandAlone></Implementation>";

// An FMI 1.0 model description around the given ScalarVariable elements (line 4 is the first variable's).
std::string md1(const std::string& variables, const std::string& implementation = standalone,
                const std::string& identifier = "m") {
  return "<?xml version=\"1.0\"?>\n<fmiModelDescription fmiVersion=\"1.0\" modelName=\"m\" modelIdentifier=\"" +
         identifier + "\" guid=\"{0}\">\n  <TypeDefinitions><Type name=\"Small\"><RealType min=\"0\" max=\"1\"/></Type>"
         "</TypeDefinitions><ModelVariables>\n" + variables + "  </ModelVariables>\n  " + implementation +
         "\n</fmiModelDescription>\n";
}
const std::string real_output = "    <ScalarVariable name=\"y\" valueReference=\"1\" causality=\"output\"><Real/></ScalarVariable>\n";

// A variable of the model description md1 writes: `attributes` after name and valueReference 1, then `typed`.
std::string variable(const std::string& name, const std::string& attributes, const std::string& typed) {
  return "    <ScalarVariable name=\"" + name + "\" valueReference=\"1\" " + attributes + ">" + typed + "</ScalarVariable>\n";
}

const std::string tool = "<Implementation><CoSimulation_Tool><Capabilities/><Model entryPoint=\"fmu://m\" "
                         "type=\"application/x-tool\"/></CoSimulation_Tool></Implementation>";

// The broken FMUs: the file written, its modelDescription.xml, the parts of the message, other entries.
const std::vector<fmu_test::Refusal> refusals = {
    {"me1.fmu", md1(real_output, ""),
     {"me1.fmu: modelDescription.xml:2: no CoSimulation element: marops imports Co-Simulation FMUs only",
      "this FMU has: ModelExchange", "<CoSimulation_StandAlone> or <CoSimulation_Tool>"}},
    {"noid1.fmu", md1(real_output, standalone, ""),
     {"modelDescription.xml:2: fmiModelDescription: expected a modelIdentifier"}},
    // The binary is looked for in linux64, for a stand-alone and for a tool FMU.
    {"nobinary1.fmu", md1(real_output),
     {"no binary for this platform: expected binaries/linux64/m.so; the FMU has binaries/ for win32 (m.dll)"},
     {{"binaries/win32/m.dll", "MZ"}}},
    {"nobinary1_tool.fmu", md1(real_output, tool),
     {"no binary for this platform: expected binaries/linux64/m.so; the FMU has binaries/ for win32 (m.dll)"},
     {{"binaries/win32/m.dll", "MZ"}}},
    // Causality and variability FMI 1.0 does not allow.
    {"ic1.fmu", md1(variable("u", "causality=\"input\" variability=\"constant\"", "<Real start=\"1\"/>")),
     {"modelDescription.xml:4: variable 'u': causality input with variability constant is not allowed"}},
    {"ci1.fmu", md1(variable("n", "causality=\"output\" variability=\"continuous\"", "<Integer/>")),
     {"variable 'n': variability continuous is only for Real variables (this one is Int32)"}},
    {"cp1.fmu", md1(variable("p", "causality=\"parameter\"", "<Real start=\"1\"/>")),
     {"causality 'parameter' is not one of FMI 1.0's input, internal, none, output (an FMI 2 term: FMI 1.0 "
      "has variability parameter and causality internal)"}},
    {"vf1.fmu", md1(variable("p", "variability=\"fixed\"", "<Real start=\"1\"/>")),
     {"variability 'fixed' is not one of FMI 1.0's constant, continuous, discrete, parameter"}},
    {"cn1.fmu", md1(variable("c", "variability=\"constant\"", "<Real/>")), {"variable 'c': a constant needs a start value"}},
    {"na1.fmu", md1(variable("a", "alias=\"sometimes\"", "<Real/>")),
     {"variable 'a': alias 'sometimes' is not one of noAlias, alias, negatedAlias"}},
    // A negated alias is minus its base: only numbers have one.
    {"nb1.fmu", md1(variable("b", "alias=\"negatedAlias\"", "<Boolean/>")),
     {"modelDescription.xml:4: variable 'b': alias negatedAlias, but the variable is Boolean: a negated "
      "alias is minus its base variable's value, which only a Real or an Integer has"}},
    {"ns1.fmu", md1(variable("s", "alias=\"negatedAlias\"", "<String/>")),
     {"variable 's': alias negatedAlias, but the variable is String"}},
    // Start values outside their own range (the variable's or its declared type's), or not numbers.
    {"range1.fmu", md1(variable("p", "variability=\"parameter\"", "<Real start=\"5\" min=\"0\" max=\"1\"/>")),
     {"modelDescription.xml:4: variable 'p': start 5 is outside its own range [0.000000, 1.000000]"}},
    {"typed1.fmu", md1(variable("q", "variability=\"parameter\"", "<Real declaredType=\"Small\" start=\"-2\"/>")),
     {"variable 'q': start -2 is outside its own range [0.000000, 1.000000]"}},
    {"int1.fmu", md1(variable("n", "variability=\"parameter\"", "<Integer start=\"1.5x\"/>")),
     {"variable 'n': start '1.5x': expected a finite number"}},
};

}  // namespace

TEST(Fmu1Validation, EveryBrokenDescriptionIsRefusedWithItsMessage) { fmu_test::expect_refusals(refusals); }

TEST(Fmu1Validation, MissingFunctionsAreListedWithTheirPrefix) {
  const std::string m = import_error(fmu_test::test_fmu("Incomplete1"));
  EXPECT_MESSAGE(m, "Incomplete1.fmu: its binary Incomplete1.so lacks the functions Incomplete1_fmiSetString, "
                    "Incomplete1_fmiDoStep that the standard requires of a Co-Simulation FMU");
}
