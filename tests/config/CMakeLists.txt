# The config layer (sim_core/config): the JSON reader, scenario loading, extends, parameter sets, value overrides and
# the scenario sections (operator inputs, environment, alarms) and the scene hull.
marops_add_test(test_config
  SOURCES json_reader_test.cpp scenario_test.cpp scenario_sections_test.cpp scene_test.cpp
  LIBS marops_config marops_models
  LABELS config)
