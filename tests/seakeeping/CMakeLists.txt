# Seakeeping library: hull geometry, hydrostatics and scaling, hydrodynamic database formats, motions, fluid memory.
marops_add_test(test_seakeeping
  SOURCES hull_offsets_test.cpp hydrostatics_test.cpp hydro_database_test.cpp wamit_io_test.cpp
          motion_rao_test.cpp radiation_fit_test.cpp hull_mesh_test.cpp reference_point_test.cpp
  LIBS marops_models_seakeeping
  LABELS seakeeping)
