// The modelDescription.xml of an exported native component, parsed and checked by the importer's own parser
// (parse_description: the standard's causality/variability/initial rules, start within min/max) and turned back into
// the core's description (core_description): every variable comes back with its name, type, causality, unit, range,
// start (parameters and inputs) and description.
#include <gtest/gtest.h>

#include <memory>
#include <set>
#include <string>

#include "core_description.hpp"
#include "description.hpp"
#include "marops/core/version.hpp"
#include "marops/fmi_export/export_guid.hpp"
#include "marops/fmi_export/model_description_writer.hpp"
#include "marops/models/register.hpp"

namespace {

using namespace marops;

fmi_export::ExportedModel exported(const std::string& type) {
  fmi_export::ExportedModel m;
  m.model_identifier = fmi_export::model_identifier_of(type);
  m.guid = fmi_export::export_guid(type, {}, version_string);
  m.start_time_s = 0.0;
  m.stop_time_s = 10.0;
  m.step_size_s = 0.01;
  m.tolerance = 1e-6;
  return m;
}

// Every variable of `native` is in `back`, in order, as the export promises (model_description_writer.hpp).
void expect_round_trip(const ModelDescription& native, const ModelDescription& back) {
  ASSERT_EQ(back.variables.size(), native.variables.size());
  for (std::size_t i = 0; i < native.variables.size(); ++i) {
    const VariableDescription& n = native.variables[i];
    const VariableDescription& b = back.variables[i];
    SCOPED_TRACE(native.type_name + " " + n.name);
    EXPECT_EQ(b.name, n.name);
    EXPECT_EQ(b.type, n.type);
    EXPECT_EQ(b.reference, n.reference);
    EXPECT_EQ(b.causality, n.causality);
    EXPECT_EQ(b.description, n.description);
    if (n.type == VariableType::real) {
      EXPECT_EQ(b.unit, n.unit);
    }
    if (n.type == VariableType::real || n.type == VariableType::integer) {
      EXPECT_EQ(b.min, n.min);
      EXPECT_EQ(b.max, n.max);
    }
    ASSERT_EQ(b.choices.size(), n.choices.size());  // an integer's named choices, as an Enumeration's items
    for (std::size_t k = 0; k < n.choices.size(); ++k) {
      EXPECT_EQ(b.choices[k].value, n.choices[k].value);
      EXPECT_EQ(b.choices[k].name, n.choices[k].name);
    }
    if (n.causality == Causality::parameter || n.causality == Causality::input) {
      if (n.type == VariableType::string) EXPECT_EQ(b.start_string, n.start_string);
      else EXPECT_EQ(b.start_real, n.start_real);  // bit-identical: written with 17 digits
    }
    if (n.causality == Causality::output) {
      EXPECT_EQ(b.direct_dependencies, n.direct_dependencies);
    }
  }
}

TEST(FmiExportDescription, MassSpringDamperRoundTripsThroughTheImporter) {
  const auto component = models::builtin_registry().create("MassSpringDamper");
  const ModelDescription& native = component->description();
  const std::string xml = fmi_export::model_description_xml(native, exported("MassSpringDamper"));
  const fmi::FmuDescription fmu = fmi::parse_description(xml, "MassSpringDamper.fmu");
  EXPECT_EQ(fmu.version, 2);
  EXPECT_EQ(fmu.model_name, "MassSpringDamper");
  EXPECT_EQ(fmu.model_identifier, "MassSpringDamper");
  EXPECT_EQ(fmu.token, exported("MassSpringDamper").guid);
  EXPECT_TRUE(fmu.can_get_set_state);
  EXPECT_TRUE(fmu.can_serialize_state);
  const ModelDescription back = fmi::core_description(fmu);
  expect_round_trip(native, back);
  // The parameters and the input by name, with their declared facts.
  const VariableDescription* m = back.find("m");
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->unit, "kg");
  EXPECT_EQ(m->min, 1e-12);
  EXPECT_EQ(m->start_real, 1.0);
  EXPECT_EQ(m->description, "mass");
  const VariableDescription* force = back.find("force");
  ASSERT_NE(force, nullptr);
  EXPECT_EQ(force->min, -1.0e9);
  EXPECT_EQ(force->max, 1.0e9);
  const VariableDescription* a = back.find("a");
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->direct_dependencies, std::vector<std::string>{"force"});
  EXPECT_TRUE(back.find("x")->direct_dependencies.empty());
  // The rest of the file, which the importer does not keep.
  EXPECT_NE(xml.find("<Unit name=\"N.s/m\"/>"), std::string::npos);
  EXPECT_NE(xml.find("<DefaultExperiment startTime=\"0\" stopTime=\"10\" tolerance=\"9.9999999999999995e-07\" "
                     "stepSize=\"0.01\"/>"),
            std::string::npos);
  EXPECT_NE(xml.find("canHandleVariableCommunicationStepSize=\"true\""), std::string::npos);
  EXPECT_NE(xml.find("<InitialUnknowns>"), std::string::npos);
}

TEST(FmiExportDescription, ChangedStartValuesAreWrittenExactly) {
  const auto component = models::builtin_registry().create("MassSpringDamper");
  ModelDescription native = component->description();
  for (VariableDescription& v : native.variables) {
    if (v.name == "k") v.start_real = 0.1 + 0.2;  // not a short decimal
  }
  const ModelDescription back = fmi::core_description(
      fmi::parse_description(fmi_export::model_description_xml(native, exported("MassSpringDamper")), "x.fmu"));
  EXPECT_EQ(back.find("k")->start_real, 0.1 + 0.2);
}

TEST(FmiExportDescription, TheGuidChangesWithTypeParametersAndVersion) {
  const std::string g = fmi_export::export_guid("MassSpringDamper", {{"k", "2"}}, "1.0");
  EXPECT_EQ(g.size(), 38u);
  EXPECT_EQ(g, fmi_export::export_guid("MassSpringDamper", {{"k", "2"}}, "1.0"));
  EXPECT_NE(g, fmi_export::export_guid("MassSpringDamper", {{"k", "3"}}, "1.0"));
  EXPECT_NE(g, fmi_export::export_guid("MassSpringDamper", {{"k", "2"}}, "1.1"));
  EXPECT_NE(g, fmi_export::export_guid("SignalGenerator", {{"k", "2"}}, "1.0"));
}

TEST(FmiExportDescription, ModelIdentifierIsACIdentifier) {
  EXPECT_EQ(fmi_export::model_identifier_of("MassSpringDamper"), "MassSpringDamper");
  EXPECT_EQ(fmi_export::model_identifier_of("a.b-c"), "a_b_c");
  EXPECT_EQ(fmi_export::model_identifier_of("3dof"), "_3dof");
}

// An integer with named choices is written as an FMI 2.0 Enumeration whose SimpleType holds the choices as Items,
// one SimpleType per distinct list (shared by the variables with the same choices), and reads back as an
// enumeration of the FMU (fmi2GetInteger on the C side) with the same choices.
TEST(FmiExportDescription, NamedChoicesAreAnEnumerationWithItems) {
  const auto component = models::builtin_registry().create("VesselModel");
  const ModelDescription& native = component->description();
  const std::string xml = fmi_export::model_description_xml(native, exported("VesselModel"));
  EXPECT_NE(xml.find("<TypeDefinitions>\n    <SimpleType name=\"wave_spectrum.choices\">\n      <Enumeration>\n"
                     "        <Item name=\"calm\" value=\"0\"/>\n        <Item name=\"jonswap\" value=\"1\"/>\n"),
            std::string::npos)
      << xml.substr(0, 2000);
  EXPECT_NE(xml.find("<Enumeration declaredType=\"wave_spectrum.choices\""), std::string::npos);
  const fmi::FmuDescription fmu = fmi::parse_description(xml, "VesselModel.fmu");
  std::size_t enumerations = 0;
  for (const fmi::FmiVariable& v : fmu.variables) {
    const VariableDescription* n = native.find(v.name);
    ASSERT_NE(n, nullptr) << v.name;
    EXPECT_EQ(v.type == fmi::FmiType::enumeration, n->type == VariableType::integer && !n->choices.empty()) << v.name;
    enumerations += v.type == fmi::FmiType::enumeration ? 1 : 0;
  }
  EXPECT_GE(enumerations, 2u);
  // A list of choices is defined once, however many variables have it.
  std::size_t types = 0;
  for (std::size_t at = xml.find("<SimpleType "); at != std::string::npos; at = xml.find("<SimpleType ", at + 1)) ++types;
  std::set<std::string> lists;
  for (const VariableDescription& v : native.variables) {
    std::string list;
    for (const auto& c : v.choices) list += std::to_string(c.value) + "=" + c.name + ";";
    if (!v.choices.empty()) lists.insert(list);
  }
  EXPECT_EQ(types, lists.size());
  const ModelDescription back = fmi::core_description(fmu);
  const VariableDescription* spectrum = back.find("wave_spectrum");
  ASSERT_NE(spectrum, nullptr);
  EXPECT_EQ(spectrum->type, VariableType::integer);
  ASSERT_EQ(spectrum->choices.size(), 8u);
  EXPECT_EQ(spectrum->choices[7].value, 7);
  EXPECT_EQ(spectrum->choices[7].name, "directional_table");
}

// Every registered native type exports a description the importer accepts and reads back unchanged.
TEST(FmiExportDescription, EveryRegistryTypeRoundTrips) {
  const ComponentRegistry& registry = models::builtin_registry();
  for (const std::string& type : registry.types()) {
    SCOPED_TRACE(type);
    const auto component = registry.create(type);
    const ModelDescription& native = component->description();
    fmi::FmuDescription fmu;
    ASSERT_NO_THROW(fmu = fmi::parse_description(fmi_export::model_description_xml(native, exported(type)),
                                                 type + ".fmu"));
    expect_round_trip(native, fmi::core_description(fmu));
  }
}

}  // namespace
