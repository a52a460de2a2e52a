# Offline reducer tests: one GoogleTest executable per test_*.cpp.
file(GLOB FDEM_POSTPROC_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${FDEM_POSTPROC_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE fdem_postproc GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../core)
  # test_study_*: the study report (engineer E), library fdem_study + its executable.
  if(name MATCHES "^test_study_" AND TARGET fdem_study)
    target_link_libraries(${name} PRIVATE fdem_study)
    target_compile_definitions(${name} PRIVATE
      FDEM_STUDY_REPORT_EXE="$<TARGET_FILE:fdem_study_report>")
    add_dependencies(${name} fdem_study_report)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endforeach()
