// SSP 1.0 import (sim_core/config: ssd_reader, ssp_parameters, ssp_units, ssp_scenario, ssp_archive): the system
// structures of tests/config/data/ssp against their equivalents, unit conversion, parameter files, mappings and
// prefixes, an .ssp built here, a Reference FMU with a linear transformation, and each refusal naming file and line.
#include "marops/config/ssp.hpp"

#include <gtest/gtest.h>
#include <zip.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "marops/core/error.hpp"
#include "marops/core/observer.hpp"
#include "marops/models/register.hpp"
#include "scenario_fixture.hpp"

namespace marops {

namespace fs = std::filesystem;

namespace {

const std::string data = std::string(MAROPS_SOURCE_DIR) + "/tests/config/data/ssp/";

using test_support::read_text;

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

using test_support::has;

// The CSV bytes of a whole run of a scenario file, every variable recorded.
std::string run_csv(const std::string& scenario, const std::string& csv) {
  Scenario s = load_scenario(scenario, models::builtin_registry());
  s.execution->add_observer(std::make_shared<CsvRecorder>(csv, std::vector<std::string>{"*"}, 1));
  initialize_scenario(s);
  s.execution->run_until(s.start_time + s.duration);
  s.execution->terminate();
  return read_text(csv);
}

// Values of variables after initialization and one step.
std::shared_ptr<LastValueObserver> after_one_step(Scenario& s, const std::vector<std::string>& names) {
  auto last = std::make_shared<LastValueObserver>(names);
  s.execution->add_observer(last);
  initialize_scenario(s);
  s.execution->step();
  return last;
}

// A small system of native components the refusals below are written into (line numbers are of this text).
const char* base = R"(<?xml version="1.0"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="base">
  <ssd:System name="root">
    <ssd:Elements>
      <ssd:Component name="msd" type="application/x-marops-component" source="marops:MassSpringDamper">
        <ssd:Connectors>
          <ssd:Connector name="force" kind="input"><ssc:Real unit="N"/></ssd:Connector>
        </ssd:Connectors>
        <!--BINDINGS-->
      </ssd:Component>
      <ssd:Component name="push" type="application/x-marops-component" source="marops:SignalGenerator">
        <ssd:Connectors>
          <ssd:Connector name="y" kind="output"><ssc:Real unit="N"/></ssd:Connector>
        </ssd:Connectors>
      </ssd:Component>
      <!--ELEMENTS-->
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="push" startConnector="y" endElement="msd" endConnector="force"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:Units>
    <ssc:Unit name="N"><ssc:BaseUnit kg="1" m="1" s="-2"/></ssc:Unit>
  </ssd:Units>
  <ssd:DefaultExperiment stopTime="1"/>
</ssd:SystemStructureDescription>
)";

std::string binding(const std::string& parameters) {
  return R"(<ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
          <ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>)" + parameters + R"(</ssv:Parameters></ssv:ParameterSet>
        </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>)";
}

class Ssp : public test_support::ScenarioFixture {
 protected:
  Ssp() : ScenarioFixture("ssp_test") {}
  // The message of loading (and initializing) base with one replacement, written as x.ssd.
  std::string error_with(const std::string& from, const std::string& to) {
    const std::string path = write("x.ssd", replace(base, from, to));
    return test_support::error_message([&] {
      Scenario s = load_scenario(path, models::builtin_registry());
      initialize_scenario(s);
    });
  }
  std::string at(int line) const { return (dir_ / "x.ssd").string() + ":" + std::to_string(line) + ": "; }
};


TEST_F(Ssp, BaseSystemLoads) {
  EXPECT_EQ(error_with("<!--ELEMENTS-->", ""), "no error");
}

TEST_F(Ssp, NativeSystemStructureGivesTheJsonScenarioResultsBitForBit) {
  const std::string a = run_csv(data + "msd.ssd", (dir_ / "ssd.csv").string());
  const std::string b = run_csv(data + "msd.json", (dir_ / "json.csv").string());
  EXPECT_GT(a.size(), 10000u);
  EXPECT_EQ(a, b);
  const SspDocument d = read_ssp_document(data + "msd.ssd");
  EXPECT_EQ(d.scenario["base_step_s"], 0.001);  // the org.marops.experiment annotation
  EXPECT_EQ(d.scenario["duration_s"], 5.0);
  EXPECT_EQ(d.scenario["components"][1]["type"], "SignalGenerator");
}

TEST_F(Ssp, TheBaseStepIsTenMillisecondsWithoutTheAnnotation) {
  const SspDocument d = read_ssp_document(data + "units.ssd");
  EXPECT_EQ(d.scenario["base_step_s"], 0.01);
}

TEST_F(Ssp, ConnectionsConvertUnitsAfterTheirLinearTransformation) {
  ScenarioOverrides o;
  o.sets = {{"length.offset", "2"}, {"temperature.offset", "20"}};
  Scenario s = load_scenario(data + "units.ssd", models::builtin_registry(), o);
  const auto last = after_one_step(s, {"a.force", "b.force", "c.force"});
  EXPECT_DOUBLE_EQ(last->value("a.force"), 2000.0);           // 2 km in m
  EXPECT_DOUBLE_EQ(last->value("b.force"), 20.0 + 273.15);    // 20 degC in K
  EXPECT_DOUBLE_EQ(last->value("c.force"), 1000.0 * (2 * 2.0 + 1));  // (2 y + 1) km in m
}

TEST_F(Ssp, UnitsOfDifferentDimensionsAreRefusedNamingBoth) {
  const std::string path = write("x.ssd", replace(read_text(data + "units.ssd"), R"(<c:Real unit="K"/>)", R"(<c:Real unit="m"/>)"));
  const std::string m = error_of(path);
  EXPECT_TRUE(has(m, path + ":26: connection temperature.y -> b.force: units 'degC' (K) and 'm' (m) have different dimensions")) << m;
}

TEST_F(Ssp, AnUndefinedUnitIsRefused) {
  const std::string m = error_with(R"(<ssc:Real unit="N"/></ssd:Connector>
        </ssd:Connectors>
        <!--BINDINGS-->)", R"(<ssc:Real unit="lbf"/></ssd:Connector>
        </ssd:Connectors>)");
  EXPECT_TRUE(has(m, at(20) + "connection push.y -> msd.force: unit 'lbf' is not defined in the <ssd:Units> of the system structure (defined: N)")) << m;
}

TEST_F(Ssp, UnitExponentsMustBeSmallIntegers) {
  // A fuzzer's input: an exponent of 7.8e32 was cast to int (undefined behaviour) before it was checked.
  for (const char* exponent : {"7.77778e+32", "1.5", "-65", "nan"}) {
    const std::string m = error_with(R"(kg="1" m="1" s="-2")", std::string(R"(kg="1" m=")") + exponent + R"(" s="-2")");
    EXPECT_TRUE(has(m, at(25) + "exponent 'm' must be an integer between -64 and 64") || has(m, "expected a number")) << exponent << ": " << m;
  }
  EXPECT_EQ(error_with(R"(kg="1" m="1" s="-2")", R"(kg="1" m="1" s="-2" rad="64")"), "no error");
}

TEST_F(Ssp, ParameterFileMappingPrefixAndSystemBinding) {
  Scenario s = load_scenario(data + "bindings.ssd", models::builtin_registry());
  const auto last = after_one_step(s, {"msd.m", "msd.k", "msd.x0", "msd.c", "push.offset", "msd.force"});
  EXPECT_EQ(last->value("msd.m"), 2.0);
  EXPECT_EQ(last->value("msd.k"), 8000.0);   // 8 kN/m through map.ssm
  EXPECT_EQ(last->value("msd.x0"), 0.5);     // 50 cm
  EXPECT_EQ(last->value("msd.c"), 0.5);      // the system's binding overrides the component's
  EXPECT_EQ(last->value("push.offset"), 3.0);
  EXPECT_EQ(last->value("msd.force"), 3.0);
  // other.m of the shared set is not msd's (prefix "msd."): nothing else was set.
  EXPECT_EQ(s.resolved["components"][0]["parameters"].size(), 4u);
  EXPECT_TRUE(has(s.value_origins.at("msd.k"), "params.ssv:7 (mapped at ")) << s.value_origins.at("msd.k");
}

TEST_F(Ssp, ParameterErrorsNameTheLineOfTheValue) {
  std::string m = error_with("<!--BINDINGS-->", binding(R"(<ssv:Parameter name="m"><ssv:Real value="-1"/></ssv:Parameter>)"));
  EXPECT_TRUE(has(m, at(12) + "msd (MassSpringDamper): parameter 'm' must be >= 1e-12")) << m;
  m = error_with("<!--BINDINGS-->", binding(R"(<ssv:Parameter name="mass"><ssv:Real value="1"/></ssv:Parameter>)"));
  EXPECT_TRUE(has(m, at(12) + "'msd' (MassSpringDamper) has no variable 'mass' (did you mean: m?)")) << m;
  m = error_with("<!--BINDINGS-->", binding(R"(<ssv:Parameter name="m"><ssv:Real value="1" unit="lb"/></ssv:Parameter>)"));
  EXPECT_TRUE(has(m, at(12) + "unit 'lb' is not defined")) << m;
  m = error_with("<!--BINDINGS-->", binding(R"(<ssv:Parameter name="m"><ssv:Real value="heavy"/></ssv:Parameter>)"));
  EXPECT_TRUE(has(m, at(12) + "attribute 'value': expected a real number, got 'heavy'")) << m;
}

namespace {

// SignalGenerator's integer kind (0 constant, 1 step, 2 ramp, 3 sine) as the enumeration Kind of base, declared at
// line 25 (the binding adds two lines); push gets a connector kind naming `enumeration` (line 15) and a binding of
// `parameters` (line 17).
const char* kind_enumeration = R"(<ssd:Enumerations><ssc:Enumeration name="Kind"><ssc:Item name="constant" value="0"/><ssc:Item name="step" value="1"/><ssc:Item name="ramp" value="2"/><ssc:Item name="sine" value="3"/></ssc:Enumeration></ssd:Enumerations>)";

std::string with_kind(const std::string& parameters, const std::string& connector = R"(<ssc:Enumeration name="Kind"/>)",
                      const std::string& enumerations = kind_enumeration) {
  std::string ssd = replace(base, R"(<ssd:Connector name="y" kind="output"><ssc:Real unit="N"/></ssd:Connector>)",
                            R"(<ssd:Connector name="y" kind="output"><ssc:Real unit="N"/></ssd:Connector><ssd:Connector name="kind" kind="parameter">)" +
                                connector + "</ssd:Connector>");
  ssd = replace(ssd, "</ssd:Connectors>\n      </ssd:Component>\n      <!--ELEMENTS-->",
                "</ssd:Connectors>" + binding(parameters) + "\n      </ssd:Component>\n      <!--ELEMENTS-->");
  return replace(ssd, "</ssd:System>", "</ssd:System>" + enumerations);
}

const std::string ramp = R"(<ssv:Parameter name="kind"><ssv:Enumeration value="ramp"/></ssv:Parameter>)";

}  // namespace

// SSP 1.0: an ssv:Enumeration's value is an item's name; its integer comes from the enumeration its connector names.
TEST_F(Ssp, EnumerationItemNamesResolveThroughTheConnectorsEnumeration) {
  Scenario s = load_scenario(write("x.ssd", with_kind(ramp)), models::builtin_registry());
  EXPECT_EQ(s.resolved["components"][1]["parameters"]["kind"], 2);
  EXPECT_TRUE(has(s.value_origins.at("push.kind"), "x.ssd:17")) << s.value_origins.at("push.kind");
  const auto last = after_one_step(s, {"push.kind"});
  EXPECT_EQ(last->value("push.kind"), 2.0);
  s.execution->terminate();
  EXPECT_EQ(read_ssp_document(write("x.ssd", with_kind(R"(<ssv:Parameter name="kind"><ssv:Enumeration value="sine"/></ssv:Parameter>)")))
                .scenario["components"][1]["parameters"]["kind"], 3);
}

// The value may name its enumeration (attribute name), one of the parameter set's own ssv:Enumerations (which win
// over the .ssd's of the same name) or of the .ssd's.
TEST_F(Ssp, AnEnumerationValueMayNameItsEnumerationInTheParameterSet) {
  write("k.ssv", R"(<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" version="1.0" name="k">
  <ssv:Parameters>
    <ssv:Parameter name="kind"><ssv:Enumeration name="Kind" value="sine"/></ssv:Parameter>
  </ssv:Parameters>
  <ssv:Enumerations><ssc:Enumeration name="Kind"><ssc:Item name="sine" value="3"/><ssc:Item name="steps" value="1"/></ssc:Enumeration></ssv:Enumerations>
</ssv:ParameterSet>)");
  std::string ssd = replace(base, "</ssd:Connectors>\n      </ssd:Component>\n      <!--ELEMENTS-->",
                            "</ssd:Connectors><ssd:ParameterBindings><ssd:ParameterBinding source=\"k.ssv\"/></ssd:ParameterBindings>\n"
                            "      </ssd:Component>\n      <!--ELEMENTS-->");
  ssd = replace(ssd, "</ssd:System>", std::string("</ssd:System>") + kind_enumeration);
  const SspDocument d = read_ssp_document(write("x.ssd", ssd));
  EXPECT_EQ(d.scenario["components"][1]["parameters"]["kind"], 3);
  // The set's own Kind, not the .ssd's: "step" is not one of its items.
  write("k.ssv", replace(read_text((dir_ / "k.ssv").string()), R"(value="sine"/>)", R"(value="step"/>)"));
  const std::string m = error_of((dir_ / "x.ssd").string());
  EXPECT_TRUE(has(m, (dir_ / "k.ssv").string() + ":4: parameter 'kind' (ssv:Enumeration): 'step' is not an item of "
                     "enumeration 'Kind' (declared at " + (dir_ / "k.ssv").string() + ":6; its items: sine, steps)")) << m;
}

TEST_F(Ssp, EnumerationItemsThatResolveToNothingAreRefusedListingTheKnownOnes) {
  auto error_in = [&](const std::string& ssd) {
    const std::string path = write("x.ssd", ssd);
    return test_support::error_message([&] {
      Scenario s = load_scenario(path, models::builtin_registry());
      initialize_scenario(s);
    });
  };
  const std::string declared = (dir_ / "x.ssd").string() + ":25";
  std::string m = error_in(with_kind(R"(<ssv:Parameter name="kind"><ssv:Enumeration value="ramps"/></ssv:Parameter>)"));
  EXPECT_TRUE(has(m, at(17) + "parameter 'kind' (ssv:Enumeration): 'ramps' is not an item of enumeration 'Kind' "
                              "(declared at " + declared + "; its items: constant, step, ramp, sine)")) << m;
  // An item's integer value is not its name.
  m = error_in(with_kind(R"(<ssv:Parameter name="kind"><ssv:Enumeration value="2"/></ssv:Parameter>)"));
  EXPECT_TRUE(has(m, at(17) + "parameter 'kind' (ssv:Enumeration): '2' is not an item of enumeration 'Kind'")) << m;
  m = error_in(with_kind(ramp, R"(<ssc:Enumeration name="Kinds"/>)"));
  EXPECT_TRUE(has(m, at(15) + "connector 'kind': enumeration 'Kinds' is not declared in the .ssd's <ssd:Enumerations> "
                              "(declared: Kind)")) << m;
  m = error_in(with_kind(R"(<ssv:Parameter name="kind"><ssv:Enumeration name="Shape" value="ramp"/></ssv:Parameter>)"));
  EXPECT_TRUE(has(m, at(17) + "parameter 'kind' (ssv:Enumeration): enumeration 'Shape' is declared neither in the "
                              "parameter set's <ssv:Enumerations> nor in the .ssd's <ssd:Enumerations> (declared: Kind)")) << m;
  // No enumeration names the item, and the native variable has no named choices of its own.
  m = error_in(with_kind(ramp, "<ssc:Integer/>"));
  EXPECT_TRUE(has(m, at(17) + "parameter 'kind' (ssv:Enumeration value 'ramp'): no enumeration names the item, and "
                              "'push.kind' (SignalGenerator) has no named choices; declare the enumeration in "
                              "<ssd:Enumerations> and name it on the connector")) << m;
  // The enumerations themselves.
  m = error_in(with_kind(ramp, R"(<ssc:Enumeration name="Kind"/>)", replace(kind_enumeration, R"(value="2")", R"(value="two")")));
  EXPECT_TRUE(has(m, at(25) + "enumeration 'Kind': item 'ramp': value 'two'; expected an integer")) << m;
  m = error_in(with_kind(ramp, R"(<ssc:Enumeration name="Kind"/>)", replace(kind_enumeration, R"(name="sine" value="3")", R"(name="sine" value="2")")));
  EXPECT_TRUE(has(m, at(25) + "enumeration 'Kind': item 'sine' has the value 2 of item 'ramp'; expected each item's value once")) << m;
  m = error_in(with_kind(ramp, R"(<ssc:Enumeration name="Kind"/>)", replace(kind_enumeration, R"(name="sine")", R"(name="step")")));
  EXPECT_TRUE(has(m, at(25) + "enumeration 'Kind': item 'step' is declared twice")) << m;
  m = error_in(with_kind(ramp, R"(<ssc:Enumeration name="Kind"/>)",
                         replace(kind_enumeration, "</ssd:Enumerations>", R"(<ssc:Enumeration name="Kind"/></ssd:Enumerations>)")));
  EXPECT_TRUE(has(m, at(25) + "enumeration 'Kind' is declared twice (first at " + declared + ")")) << m;
}

// A native component's variable with named choices gives the items' values when no enumeration of the files does.
TEST_F(Ssp, ANativeVariablesNamedChoicesResolveItemNames) {
  const auto ship = [&](const std::string& item) {
    return replace(base, "<!--ELEMENTS-->",
                   R"(<ssd:Component name="ship" type="application/x-marops-component" source="marops:VesselModel">)" +
                       binding(R"(<ssv:Parameter name="wave_spectrum"><ssv:Enumeration value=")" + item + R"("/></ssv:Parameter>)") +
                       "</ssd:Component>");
  };
  Scenario s = load_scenario(write("x.ssd", ship("jonswap")), models::builtin_registry());
  EXPECT_EQ(s.resolved["components"][2]["parameters"]["wave_spectrum"], 1);
  const std::string m = error_of(write("x.ssd", ship("jonswapp")));
  EXPECT_TRUE(has(m, at(19) + "parameter 'wave_spectrum' (ssv:Enumeration value 'jonswapp'): 'jonswapp' is not one of "
                              "the choices of 'ship.wave_spectrum' (VesselModel): calm, jonswap, pierson_moskowitz, "
                              "regular, custom_table, measured_series, torsethaugen, directional_table")) << m;
}

TEST_F(Ssp, UnreadableParameterFilesNameTheBinding) {
  std::string m = error_with("<!--BINDINGS-->", R"(<ssd:ParameterBindings><ssd:ParameterBinding source="none.ssv"/></ssd:ParameterBindings>)");
  EXPECT_TRUE(has(m, at(11) + "cannot read '" + (dir_ / "none.ssv").string() + "'")) << m;
  write("p.ssv", R"(<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="p"/>)");
  m = error_with("<!--BINDINGS-->", R"(<ssd:ParameterBindings><ssd:ParameterBinding source="p.ssv">
          <ssd:ParameterMapping source="none.ssm"/></ssd:ParameterBinding></ssd:ParameterBindings>)");
  EXPECT_TRUE(has(m, at(12) + "cannot read '" + (dir_ / "none.ssm").string() + "'")) << m;
  write("p.ssv", "<ssv:ParameterSet");
  m = error_with("<!--BINDINGS-->", R"(<ssd:ParameterBindings><ssd:ParameterBinding source="p.ssv"/></ssd:ParameterBindings>)");
  EXPECT_TRUE(has(m, (dir_ / "p.ssv").string() + ":1: not well-formed XML")) << m;
}

TEST_F(Ssp, NotXmlWrongRootNamespaceAndVersion) {
  const std::string path = write("x.ssd", "{ \"name\": \"a JSON file\" }");
  EXPECT_EQ(error_of(path), path + ":1: not well-formed XML (No document element found)");
  std::string m = error_with("<ssd:SystemStructureDescription", "<ssd:SystemStructure");
  EXPECT_TRUE(has(m, "not well-formed XML")) << m;
  m = error_with("SSP1/SystemStructureDescription", "SSP2/SystemStructureDescription");
  EXPECT_TRUE(has(m, at(2) + "expected the root element <ssd:SystemStructureDescription> of namespace "
                             "http://ssp-standard.org/SSP1/SystemStructureDescription, got <ssd:SystemStructureDescription> "
                             "(namespace 'http://ssp-standard.org/SSP2/SystemStructureDescription')")) << m;
  m = error_with(R"(version="1.0" name="base")", R"(version="2.0" name="base")");
  EXPECT_TRUE(has(m, at(2) + "version '2.0': marops reads SSP 1.0")) << m;
}

TEST_F(Ssp, MissingAttributesAndDuplicateComponents) {
  std::string m = error_with(R"(<ssd:Component name="push" )", R"(<ssd:Component )");
  EXPECT_TRUE(has(m, at(13) + "<ssd:Component> has no attribute 'name'")) << m;
  m = error_with("<!--ELEMENTS-->", R"(<ssd:Component name="push" type="application/x-marops-component" source="marops:SignalGenerator"/>)");
  EXPECT_TRUE(has(m, at(18) + "component 'push' is defined twice (first at " + (dir_ / "x.ssd").string() + ":13)")) << m;
  m = error_with("marops:SignalGenerator", "marops:SignalGenerater");
  EXPECT_TRUE(has(m, at(13) + "unknown component type 'SignalGenerater' (did you mean: SignalGenerator?)")) << m;
}

TEST_F(Ssp, UnknownElementsAndConnectorsInConnections) {
  std::string m = error_with(R"(startElement="push")", R"(startElement="pusher")");
  EXPECT_TRUE(has(m, at(21) + "startElement 'pusher': the system has no component of that name (did you mean: push?)")) << m;
  m = error_with(R"(endConnector="force")", R"(endConnector="forces")");
  EXPECT_TRUE(has(m, at(21) + "endConnector 'forces': component 'msd' declares no connector of that name in its "
                              "<ssd:Connectors> (did you mean: force?)")) << m;
  m = error_with(R"(startElement="push" )", "");
  EXPECT_TRUE(has(m, at(21) + "a connection without startElement joins a connector of the system itself ('y')")) << m;
}

TEST_F(Ssp, ADeclaredConnectorMustBeAVariableOfItsComponent) {
  std::string ssd = replace(base, R"(<ssd:Connector name="force" kind="input">)", R"(<ssd:Connector name="forc" kind="input">)");
  const std::string path = write("x.ssd", replace(ssd, R"(endConnector="force")", R"(endConnector="forc")"));
  const std::string m = error_of(path);
  // The connection names the declared connector; the declaration is checked before the connection, at its line.
  EXPECT_TRUE(has(m, at(9) + "connector 'forc': component 'msd' (MassSpringDamper) has no variable of that name "
                             "(did you mean: force")) << m;
}

TEST_F(Ssp, UnsupportedStructuresAreRefused) {
  std::string m = error_with("<!--ELEMENTS-->", R"(<ssd:System name="inner"/>)");
  EXPECT_TRUE(has(m, at(18) + "a nested <ssd:System>: marops reads one flat system")) << m;
  m = error_with("<!--ELEMENTS-->", R"(<ssd:SignalDictionaryReference name="d" dictionary="x"/>)");
  EXPECT_TRUE(has(m, at(18) + "signal dictionary references are not supported")) << m;
  m = error_with("<!--ELEMENTS-->", R"(<ssd:Component name="sub" type="application/x-ssp-package" source="sub.ssp"/>)");
  EXPECT_TRUE(has(m, at(18) + "component 'sub': type 'application/x-ssp-package'; marops imports")) << m;
  m = error_with("</ssd:Connections>", R"(</ssd:Connections><ssd:SignalDictionaries/>)");
  EXPECT_TRUE(has(m, at(22) + "signal dictionaries are not supported by marops")) << m;
}

TEST_F(Ssp, AnArchiveRunsLikeItsSystemStructure) {
  // An .ssp with the files of bindings.ssd under resources/, zipped here with libzip.
  std::string ssd = read_text(data + "bindings.ssd");
  ssd = replace(ssd, R"(source="params.ssv")", R"(source="resources/params.ssv")");
  ssd = replace(ssd, R"(source="map.ssm")", R"(source="resources/map.ssm")");
  const std::string ssp = (dir_ / "bindings.ssp").string();
  int code = 0;
  zip_t* z = zip_open(ssp.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &code);
  ASSERT_NE(z, nullptr);
  const std::vector<std::pair<std::string, std::string>> files = {
      {"SystemStructure.ssd", ssd}, {"resources/params.ssv", read_text(data + "params.ssv")}, {"resources/map.ssm", read_text(data + "map.ssm")}};
  for (const auto& [name, text] : files) {
    zip_source_t* src = zip_source_buffer(z, text.data(), text.size(), 0);
    ASSERT_GE(zip_file_add(z, name.c_str(), src, ZIP_FL_OVERWRITE), 0);
  }
  ASSERT_EQ(zip_close(z), 0);
  const std::string cache = (dir_ / "cache").string();
  ::setenv("XDG_CACHE_HOME", cache.c_str(), 1);
  const std::string a = run_csv(ssp, (dir_ / "ssp.csv").string());
  const std::string b = run_csv(data + "bindings.ssd", (dir_ / "ssd.csv").string());
  ::unsetenv("XDG_CACHE_HOME");
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, b);

  const std::string not_zip = write("x.ssp", "not a zip");
  EXPECT_TRUE(has(error_of(not_zip), not_zip + ": not a zip archive; an .ssp is a zip file with SystemStructure.ssd")) << error_of(not_zip);
}

TEST_F(Ssp, OspSystemStructureGivesTheJsonScenarioResultsBitForBit) {
  const std::string osp = data + "osp/OspSystemStructure.xml";
  auto run = [&](const std::string& scenario, const std::string& csv) {
    ScenarioOverrides o;
    o.duration_s = 5.0;  // OSP-IS has no stop time
    Scenario s = load_scenario(scenario, models::builtin_registry(), o);
    s.execution->add_observer(std::make_shared<CsvRecorder>(csv, std::vector<std::string>{"*"}, 1));
    initialize_scenario(s);
    s.execution->run_until(s.duration);
    s.execution->terminate();
    return read_text(csv);
  };
  const std::string a = run(osp, (dir_ / "osp.csv").string());
  EXPECT_GT(a.size(), 10000u);
  EXPECT_EQ(a, run(data + "msd.json", (dir_ / "json.csv").string()));
  EXPECT_EQ(read_ssp_document(osp).scenario["components"][1]["step_s"], 0.001);
}

TEST_F(Ssp, OspSystemStructureRefusalsNameFileAndLine) {
  const std::string text = read_text(data + "osp/OspSystemStructure.xml");
  fs::create_directories(dir_ / "a");
  auto error = [&](const std::string& from, const std::string& to) {
    const std::string path = write("a/OspSystemStructure.xml", replace(text, from, to));
    return test_support::error_message([&] {
      Scenario s = load_scenario(path, models::builtin_registry());
      initialize_scenario(s);
    });
  };
  const std::string file = (dir_ / "a" / "OspSystemStructure.xml").string();
  std::string m = error(R"(<Variable simulator="msd" name="force"/>)", R"(<Variable simulator="msd" name="forse"/>)");
  EXPECT_TRUE(has(m, file + ":26: ") && has(m, "forse") && has(m, "did you mean: force")) << m;
  m = error(R"(<Variable simulator="push" name="y"/>)", R"(<Variable simulator="pusher" name="y"/>)");
  EXPECT_TRUE(has(m, file + ":27: simulator 'pusher': the system has no simulator of that name (did you mean: push?)")) << m;
  m = error(R"(<InitialValue variable="k"><Real value="4"/>)", R"(<InitialValue variable="k"><Real value="-4"/>)");
  EXPECT_TRUE(has(m, file + ":12: msd (MassSpringDamper): parameter 'k'")) << m;
  m = error(R"(<VariableConnection>
      <Variable simulator="push" name="y"/>
      <Variable simulator="msd" name="force"/>
    </VariableConnection>)", R"(<SignalConnection signal="s"/>)");
  EXPECT_TRUE(has(m, file + ":26: <SignalConnection>: marops reads VariableConnection (signal and group connections are not supported)")) << m;
  m = error(R"(OSPSystemStructure")", R"(OSPSystemStructure2")");
  EXPECT_TRUE(has(m, file + ":4: expected the root element <OspSystemStructure>")) << m;
}

TEST_F(Ssp, ReferenceFmuWithALinearTransformation) {
  const char* env = std::getenv("MAROPS_FMU_DIR");
  const std::string fmu = std::string(env && *env ? env : MAROPS_FMU_DIR) + "/reference-fmi2/Feedthrough.fmu";
  if (!fs::exists(fmu)) {
    GTEST_SKIP() << "the Reference FMUs are not there (" << fmu
                 << "): put the shared test files next to the source tree or set MAROPS_FMU_DIR";
  }
  std::string ssd = replace(base, R"(<ssd:Component name="msd" type="application/x-marops-component" source="marops:MassSpringDamper">)",
                            R"(<ssd:Component name="msd" source=")" + fmu + R"(">)");
  ssd = replace(ssd, R"(name="force" kind="input"><ssc:Real unit="N"/>)", R"(name="Float64_continuous_input" kind="input"><ssc:Real/></ssd:Connector><ssd:Connector name="Enumeration_input" kind="input"><ssc:Enumeration name="Option"/>)");
  ssd = replace(ssd, "</ssd:System>", R"(</ssd:System><ssd:Enumerations><ssc:Enumeration name="Option"><ssc:Item name="Option 1" value="1"/><ssc:Item name="Option 2" value="2"/></ssc:Enumeration></ssd:Enumerations>)");
  ssd = replace(ssd, R"(endConnector="force"/>)", R"(endConnector="Float64_continuous_input">
        <ssc:LinearTransformation factor="2" offset="1"/></ssd:Connection>)");
  // Every value type through a binding, with an inline mapping and its transformation.
  ssd = replace(ssd, "<!--BINDINGS-->", R"(<ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
          <ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>
            <ssv:Parameter name="fixed"><ssv:Real value="1.5"/></ssv:Parameter>
            <ssv:Parameter name="Int32_input"><ssv:Integer value="-7"/></ssv:Parameter>
            <ssv:Parameter name="Boolean_input"><ssv:Boolean value="true"/></ssv:Parameter>
            <ssv:Parameter name="String_input"><ssv:String value="ahoy"/></ssv:Parameter>
            <ssv:Parameter name="Enumeration_input"><ssv:Enumeration value="Option 2"/></ssv:Parameter>
          </ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues>
          <ssd:ParameterMapping><ssm:ParameterMapping xmlns:ssm="http://ssp-standard.org/SSP1/SystemStructureParameterMapping" version="1.0">
            <ssm:MappingEntry source="fixed" target="Float64_fixed_parameter"><ssc:LinearTransformation factor="2" offset="0.5"/></ssm:MappingEntry>
          </ssm:ParameterMapping></ssd:ParameterMapping>
        </ssd:ParameterBinding></ssd:ParameterBindings>)");
  const std::string path = write("ft.ssd", ssd);
  ::setenv("XDG_CACHE_HOME", (dir_ / "cache").string().c_str(), 1);
  ScenarioOverrides o;
  o.sets = {{"push.offset", "3"}};
  Scenario s = load_scenario(path, models::builtin_registry(), o);
  EXPECT_EQ(s.resolved["components"][0]["type"], "fmu");
  EXPECT_EQ(s.resolved["components"][0]["parameters"]["String_input"], "ahoy");
  const auto last = after_one_step(s, {"msd.Float64_continuous_input", "msd.Float64_continuous_output", "msd.Float64_fixed_parameter",
                                       "msd.Int32_output", "msd.Boolean_output", "msd.Enumeration_output"});
  EXPECT_EQ(last->value("msd.Float64_continuous_input"), 7.0);  // 2 * 3 + 1
  EXPECT_EQ(last->value("msd.Float64_continuous_output"), 7.0);
  EXPECT_EQ(last->value("msd.Float64_fixed_parameter"), 3.5);  // 2 * 1.5 + 0.5
  EXPECT_EQ(last->value("msd.Int32_output"), -7.0);
  EXPECT_EQ(last->value("msd.Boolean_output"), 1.0);
  EXPECT_EQ(last->value("msd.Enumeration_output"), 2.0);
  s.execution->terminate();

  // A connector the FMU does not have, at its line, with the FMU's close names.
  const std::string typo = write("typo.ssd", replace(replace(ssd, R"(<ssd:Connector name="Float64_continuous_input")", R"(<ssd:Connector name="Float64_continous_input")"),
                                                     R"(endConnector="Float64_continuous_input")", R"(endConnector="Float64_continous_input")"));
  const std::string m = error_of(typo);
  ::unsetenv("XDG_CACHE_HOME");
  EXPECT_TRUE(has(m, typo + ":9: connector 'Float64_continous_input': component 'msd' (")) << m;
  EXPECT_TRUE(has(m, "did you mean: Float64_continuous_input")) << m;
}

}  // namespace

}  // namespace marops
