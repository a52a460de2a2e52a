# Offline reducer tests: one GoogleTest executable per test_*.cpp.
file(GLOB FDEM_POSTPROC_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${FDEM_POSTPROC_TESTS})
  get_filename_component(name ${src} NAME_WE)
  if(name STREQUAL "test_in_run_equals_offline")
    continue()  # needs the plugin: added below
  endif()
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE fdem_postproc GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../core)
  # test_study_*: the study report and the runner's tool, library fdem_study + its
  # executables (fdem_study_report, fdem_case).
  if(name MATCHES "^test_study_" AND TARGET fdem_study)
    target_link_libraries(${name} PRIVATE fdem_study)
    target_compile_definitions(${name} PRIVATE
      FDEM_STUDY_REPORT_EXE="$<TARGET_FILE:fdem_study_report>"
      FDEM_CASE_EXE="$<TARGET_FILE:fdem_case>"
      FDEM_GROUP_REPORT_EXE="$<TARGET_FILE:fdem_group_report>"
      FDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    add_dependencies(${name} fdem_study_report fdem_case fdem_group_report)
  endif()
  # test_study_snapshot writes packing folders with the plugin tests' writers.
  if(name STREQUAL "test_study_snapshot")
    target_link_libraries(${name} PRIVATE fdem_test_packing)
  endif()
  if(name MATCHES "^test_paraview_")
    target_link_libraries(${name} PRIVATE fdem_paraview)
  endif()
  if(name MATCHES "^test_sweep_")
    target_link_libraries(${name} PRIVATE fdem_sweep_lib)
  endif()
  if(name STREQUAL "test_metrics_cli")
    target_compile_definitions(${name} PRIVATE FDEM_METRICS_EXE="$<TARGET_FILE:fdem_metrics>")
    add_dependencies(${name} fdem_metrics)
  endif()
  # test_reduce_cli and test_reduce_rose_png run the fdem_reduce executable.
  if(name STREQUAL "test_reduce_cli" OR name STREQUAL "test_reduce_rose_png")
    target_compile_definitions(${name} PRIVATE FDEM_REDUCE_EXE="$<TARGET_FILE:fdem_reduce>")
    add_dependencies(${name} fdem_reduce)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endforeach()

# In-run compute fdem/micro against fdem_reduce: small LIGGGHTS runs of seconds each
# (label plugin), one at a time.
if(TARGET liggghts_fdem AND TARGET fdem_test_packing)
  add_executable(test_in_run_equals_offline test_in_run_equals_offline.cpp)
  target_link_libraries(test_in_run_equals_offline PRIVATE fdem_test_packing GTest::gtest_main)
  target_compile_definitions(test_in_run_equals_offline PRIVATE
    FDEM_DRIVER="$<TARGET_FILE:liggghts_fdem>"
    FDEM_REDUCE="$<TARGET_FILE:fdem_reduce>"
    FDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(test_in_run_equals_offline liggghts_fdem fdem_reduce)
  # One label only: gtest_discover_tests would split a list value and lose RUN_SERIAL.
  # (TIMEOUT outside PROPERTIES would be the discovery's own timeout, its old name.)
  gtest_discover_tests(test_in_run_equals_offline
                       PROPERTIES LABELS plugin RUN_SERIAL TRUE TIMEOUT 600
                       DISCOVERY_TIMEOUT 30)
endif()
