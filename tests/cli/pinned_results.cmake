cmake_minimum_required(VERSION 3.25)
# Pins the results of the default crane scenario (120 s) and the seed's case study 2 (450 s) by the SHA-256 of
# results.csv with every output of every instance recorded (the list in data/pinned_outputs.txt, explicit names so that
# adding or removing an unrelated variable does not move the pin). The hashes were taken with the code before the
# refactoring of issue 9 (commit ea5ab3d); a change that alters the physics on purpose re-pins them and says why in its
# commit message and docs/models/.
# Re-pinned for issue 11 (the ship moves like Gunnerus): gunnerus_vessel.json now sets hydro_database, so the vessel
# runs Cummins' equation with the strip-theory database (A(inf), fluid memory, restoring, excitation) instead of the
# constant added mass, parameter restoring and box Froude-Krylov forces. Without hydro_database the old model is
# unchanged (the old 120 s pin 8a628319... is reproduced with hydro_database cleared and the old damping ratios).
# The database is scenarios/data/gunnerus_hydro.txt as `marops hydro` writes it (content hash 590d95f4191adfe1).
# Re-pinned for issue 11 item 5 (viscous roll damping from the hull): the database now carries Ikeda's bare-hull roll
# damping (friction 8551 N m s linear, eddy 2.583e5 kg m^2 quadratic; content hash 1b5f5fe4b21e0ea5) and
# gunnerus_vessel.json sets linear_damping_roll 0 (Ikeda replaces the VERES 9.4e5 N m s): total roll damping about 3.4 %
# of critical at 2-5 deg instead of 7.4 %. With the previous database and parameter set the code reproduces the previous
# pins 8fb8917c... and bbf940cb... bit for bit.
# Re-pinned for the speed-up of issues 11/12: the vessel's wave phases are rotated from an exact anchor instead of a
# cos/sin per component per call (equal within a few units of rounding of the phase, tests/ocean/wave_phasors_test.cpp),
# and the crane extrapolates the ship's motion to third order (ship_motion_extrapolation 3: the jerk from the last two
# acceleration samples) with the tip's motion relative to the CG fitted by a degree-4 polynomial per step instead of
# central differences. Against the same run at a 1 ms base step the wire tension's worst deviation over 10-60 s fell
# from 1.93 N to 0.31 N (the tip and payload positions' deviation, 2e-4 to 1e-3 m from the coupling's step delay, is
# the same either way) and the crane's CVODE from 2.11 to 1.14 steps per macro step (docs/models/crane.md).
# With ship_motion_extrapolation 2 the crane's old extrapolation is kept, not its old bits. The pins below are of both
# changes together (the roll damping and the speed-up were made side by side and merged).
# Re-pinned for issue 12 (the crane's error-test failures in two seas): the vessel's force RAO is interpolated in
# heading by a periodic cubic Hermite (Catmull-Rom tangents) instead of linearly, and each component's coefficient is
# carried from its look-up heading to the state's heading to second order inside every right-hand-side call, so the
# wave load no longer jumps at a look-up (docs/models/vessel.md, "First-order wave forces"). Against the same 60 s at
# a 1 ms base step the wire tension's worst deviation over 10-60 s is 0.25 N (was 0.31 N); the frequency-domain
# comparison of tests/vessel/vessel_cummins_test.cpp at 45 deg roll moved from +3.5 % to -0.2 %.
# Usage: cmake -DMAROPS_BIN=... -DSOURCE_DIR=... -DWORK_DIR=... -P pinned_results.cmake
file(STRINGS ${SOURCE_DIR}/tests/cli/data/pinned_outputs.txt outputs)
list(JOIN outputs "," record)
set(cases
  "gunnerus_crane_120s|scenarios/gunnerus_crane.json|--duration,120|75e858bc29fe931b7bb5eeb4ed4b850ba91ae92547ff19fd31f1d75f4676f2e2"
  "case2_crane_operations|scenarios/case_studies/case2_crane_operations.json||2a95995077f98fb04bbe3f17529bffe90a7195765ab34be0a61f92d7745459b6")
set(failed 0)
foreach(case IN LISTS cases)
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 scenario)
  list(GET parts 2 extra)
  string(REPLACE "," ";" extra "${extra}")
  list(GET parts 3 expected)
  string(REPLACE ";" " " extra_text "${extra}")
  set(out ${WORK_DIR}/pinned_${name})
  file(REMOVE_RECURSE ${out})
  execute_process(COMMAND ${MAROPS_BIN} run ${SOURCE_DIR}/${scenario} ${extra} --record ${record} --out ${out} --quiet
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(SEND_ERROR "${name}: marops run failed (exit ${rc}): ${err}")
    set(failed 1)
    continue()
  endif()
  file(SHA256 ${out}/results.csv actual)
  if(actual STREQUAL expected)
    message(STATUS "${name}: results.csv SHA-256 ${actual} as pinned")
  else()
    message(SEND_ERROR "${name}: results.csv SHA-256 ${actual}, pinned ${expected} (marops run ${scenario} ${extra_text}): "
                       "the simulation results changed")
    set(failed 1)
  endif()
endforeach()
if(failed)
  message(FATAL_ERROR "pinned results differ")
endif()
