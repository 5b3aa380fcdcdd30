// The validation of FMI 1.0 FMUs: a Model Exchange FMU (no Co-Simulation implementation), no model identifier, the
// binary's missing functions (named with their prefix), causality and variability FMI 1.0 does not allow, start values
// outside their own range (the variable's or its declared type's). The FMUs are written by the test, but the one with
// missing functions (Incomplete1, built with the tests).
#include "fmu_isolation_support.hpp"
#include "fmu_zip_support.hpp"

namespace {

using fmu_test::import_error;
using fmu_test::write_zip;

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

std::string error_of(const std::string& name, const std::string& variables) {
  return import_error(write_zip(name, {{"modelDescription.xml", md1(variables)}}));
}

}  // namespace

TEST(Fmu1Validation, AModelExchangeFmuIsRefused) {
  const std::string m = import_error(write_zip("me1.fmu", {{"modelDescription.xml", md1(real_output, "")}}));
  EXPECT_MESSAGE(m, "me1.fmu: modelDescription.xml:2: no CoSimulation element: marops imports Co-Simulation FMUs only");
  EXPECT_MESSAGE(m, "this FMU has: ModelExchange");
  EXPECT_MESSAGE(m, "<CoSimulation_StandAlone> or <CoSimulation_Tool>");
}

TEST(Fmu1Validation, AModelIdentifierIsRequired) {
  EXPECT_MESSAGE(import_error(write_zip("noid1.fmu", {{"modelDescription.xml", md1(real_output, standalone, "")}})),
                 "modelDescription.xml:2: fmiModelDescription: expected a modelIdentifier");
}

TEST(Fmu1Validation, ABinaryIsLookedForInLinux64ForStandAloneAndToolFmus) {
  for (const std::string& implementation :
       {standalone, std::string("<Implementation><CoSimulation_Tool><Capabilities/><Model entryPoint=\"fmu://m\" "
                                "type=\"application/x-tool\"/></CoSimulation_Tool></Implementation>")}) {
    EXPECT_MESSAGE(import_error(write_zip("nobinary1.fmu", {{"modelDescription.xml", md1(real_output, implementation)},
                                                            {"binaries/win32/m.dll", "MZ"}})),
                   "no binary for this platform: expected binaries/linux64/m.so; the FMU has binaries/ for win32 (m.dll)");
  }
}

TEST(Fmu1Validation, MissingFunctionsAreListedWithTheirPrefix) {
  const std::string m = import_error(fmu_test::test_fmu("Incomplete1"));
  EXPECT_MESSAGE(m, "Incomplete1.fmu: its binary Incomplete1.so lacks the functions Incomplete1_fmiSetString, "
                    "Incomplete1_fmiDoStep that the standard requires of a Co-Simulation FMU");
}

TEST(Fmu1Validation, CausalityAndVariabilityFmi1DoesNotAllow) {
  EXPECT_MESSAGE(error_of("ic1.fmu", "    <ScalarVariable name=\"u\" valueReference=\"1\" causality=\"input\" variability=\"constant\"><Real start=\"1\"/></ScalarVariable>\n"),
                 "modelDescription.xml:4: variable 'u': causality input with variability constant is not allowed");
  EXPECT_MESSAGE(error_of("ci1.fmu", "    <ScalarVariable name=\"n\" valueReference=\"1\" causality=\"output\" variability=\"continuous\"><Integer/></ScalarVariable>\n"),
                 "variable 'n': variability continuous is only for Real variables (this one is Int32)");
  EXPECT_MESSAGE(error_of("cp1.fmu", "    <ScalarVariable name=\"p\" valueReference=\"1\" causality=\"parameter\"><Real start=\"1\"/></ScalarVariable>\n"),
                 "causality 'parameter' is not one of FMI 1.0's input, internal, none, output (an FMI 2 term: FMI 1.0 "
                 "has variability parameter and causality internal)");
  EXPECT_MESSAGE(error_of("vf1.fmu", "    <ScalarVariable name=\"p\" valueReference=\"1\" variability=\"fixed\"><Real start=\"1\"/></ScalarVariable>\n"),
                 "variability 'fixed' is not one of FMI 1.0's constant, continuous, discrete, parameter");
  EXPECT_MESSAGE(error_of("cn1.fmu", "    <ScalarVariable name=\"c\" valueReference=\"1\" variability=\"constant\"><Real/></ScalarVariable>\n"),
                 "variable 'c': a constant needs a start value");
  EXPECT_MESSAGE(error_of("na1.fmu", "    <ScalarVariable name=\"a\" valueReference=\"1\" alias=\"sometimes\"><Real/></ScalarVariable>\n"),
                 "variable 'a': alias 'sometimes' is not one of noAlias, alias, negatedAlias");
  EXPECT_MESSAGE(error_of("nb1.fmu", "    <ScalarVariable name=\"b\" valueReference=\"1\" alias=\"negatedAlias\"><Boolean/></ScalarVariable>\n"),
                 "modelDescription.xml:4: variable 'b': alias negatedAlias, but the variable is Boolean: a negated "
                 "alias is minus its base variable's value, which only a Real or an Integer has");
  EXPECT_MESSAGE(error_of("ns1.fmu", "    <ScalarVariable name=\"s\" valueReference=\"1\" alias=\"negatedAlias\"><String/></ScalarVariable>\n"),
                 "variable 's': alias negatedAlias, but the variable is String");
}

TEST(Fmu1Validation, StartOutsideItsOwnRange) {
  EXPECT_MESSAGE(error_of("range1.fmu", "    <ScalarVariable name=\"p\" valueReference=\"1\" variability=\"parameter\"><Real start=\"5\" min=\"0\" max=\"1\"/></ScalarVariable>\n"),
                 "modelDescription.xml:4: variable 'p': start 5 is outside its own range [0.000000, 1.000000]");
  // The range of its declared type.
  EXPECT_MESSAGE(error_of("typed1.fmu", "    <ScalarVariable name=\"q\" valueReference=\"1\" variability=\"parameter\"><Real declaredType=\"Small\" start=\"-2\"/></ScalarVariable>\n"),
                 "variable 'q': start -2 is outside its own range [0.000000, 1.000000]");
  EXPECT_MESSAGE(error_of("int1.fmu", "    <ScalarVariable name=\"n\" valueReference=\"1\" variability=\"parameter\"><Integer start=\"1.5x\"/></ScalarVariable>\n"),
                 "variable 'n': start '1.5x': expected a finite number");
}
