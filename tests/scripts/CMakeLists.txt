# Tests of the shell scripts under scripts/ (no MPI, no LIGGGHTS: stand-in jobs).
add_test(NAME scripts.progress COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_progress.sh)
set_tests_properties(scripts.progress PROPERTIES TIMEOUT 120
  ENVIRONMENT "FDEM_CASE=$<TARGET_FILE:fdem_case>")
