# FMU export (sim_core/fmi_export): the generated modelDescription.xml read back by the importer's own parser and
# checks (sim_core/fmi/src, private to marops_fmi: its folder is added here).
marops_add_test(test_fmi_export
  SOURCES model_description_export_test.cpp
  LIBS marops_fmi_export marops_fmi marops_models
  LABELS fmi)
target_include_directories(test_fmi_export PRIVATE ${PROJECT_SOURCE_DIR}/sim_core/fmi/src)
