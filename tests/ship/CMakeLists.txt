# The ship chain: DP (observer, controller, waypoints, allocation), propulsion (thrusters, drives) and power plant,
# unit tests against independent calculations, and the integrated DP tests with the VesselModel.
marops_add_test(test_ship
  SOURCES thruster_test.cpp power_plant_test.cpp allocator_test.cpp dp_controller_test.cpp passive_observer_test.cpp
          waypoint_provider_test.cpp parameters_test.cpp state_test.cpp dp_vessel_test.cpp
  LIBS marops_models marops_config
  LABELS ship)

# The allocation test replaces the global operator new, so it gets an executable of its own.
marops_add_test(test_ship_allocation SOURCES allocation_test.cpp LIBS marops_models marops_config marops_allocation_counter LABELS ship)
