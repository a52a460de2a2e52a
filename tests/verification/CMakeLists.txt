# Verification of the DEM physics against answers known in advance (CTest label
# "verification"): small liggghts_fdem runs on packings the tests write themselves, each
# compared with an analytic result. One test source per physical question.
if(TARGET liggghts_fdem)
  set(verification_sources
      test_affine_kinematics.cpp
      test_normal_restitution.cpp
      test_coulomb_friction.cpp
      test_energy_conservation.cpp
      test_clump_rigid_body.cpp
      test_clump_kinematics.cpp
      test_love_weber_static.cpp
      test_loading_paths.cpp)
  add_executable(test_verification ${verification_sources}
                 ${PROJECT_SOURCE_DIR}/tests/plugin/run_helpers.cpp)
  target_include_directories(test_verification PRIVATE ${PROJECT_SOURCE_DIR}/tests/plugin)
  target_link_libraries(test_verification PRIVATE fdem_test_packing fdem_core GTest::gtest_main)
  target_compile_definitions(test_verification PRIVATE
    FDEM_DRIVER="$<TARGET_FILE:liggghts_fdem>"
    FDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FDEM_TEST_WORKDIR="${CMAKE_CURRENT_BINARY_DIR}/verification_runs")
  add_dependencies(test_verification liggghts_fdem)
  # Each case is a LIGGGHTS run of a few seconds: one at a time, as the plugin runs.
  # Three times: every packing (discs too, as one-sphere bodies) with fix multisphere and
  # with fix fdem/rigid2d, and with the input scripts' default integrator, auto, which
  # runs discs as plain spheres (fix fdem/nve/disc) and clumps as fdem/rigid2d bodies
  # (tests/plugin/run_helpers.h, FDEM_INTEGRATOR).
  # gtest_discover_tests flattens its PROPERTIES into name/value pairs, so a list value
  # ("verification;long") would shift every later pair and RUN_SERIAL would be lost: the
  # labels are the directory's instead (every test here is a verification run).
  set_property(DIRECTORY PROPERTY LABELS verification long)
  foreach(integrator multisphere rigid2d auto)
    gtest_discover_tests(test_verification TEST_PREFIX "${integrator}."
                         PROPERTIES RUN_SERIAL TRUE TIMEOUT 600
                         ENVIRONMENT FDEM_INTEGRATOR=${integrator})
  endforeach()
endif()
