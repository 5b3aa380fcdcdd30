# End-to-end tests of the `marops` command line (runs the real binary).
if(TARGET marops)
  marops_add_test(test_cli SOURCES cli_test.cpp LIBS marops_core LABELS cli)
  target_compile_definitions(test_cli PRIVATE MAROPS_BIN="$<TARGET_FILE:marops>")
  add_dependencies(test_cli marops)
endif()

# The SVG plot module of the applications (server/apps/plot), on its own; its output is parsed with pugixml.
find_package(pugixml REQUIRED)
marops_add_test(test_plot SOURCES plot_svg_test.cpp LIBS marops_app pugixml::pugixml LABELS cli)
