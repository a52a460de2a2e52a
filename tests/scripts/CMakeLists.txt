# Tests of the shell scripts under scripts/ (no MPI, no LIGGGHTS: stand-in jobs), and of
# the executables as a user starts them (--version, --help, from another folder, installed).
add_test(NAME scripts.progress COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_progress.sh)
set_tests_properties(scripts.progress PROPERTIES TIMEOUT 120
  ENVIRONMENT "FDEM_CASE=$<TARGET_FILE:fdem_case>")

# --help of every shell script: usage, exit 0, no side effect (tests/scripts/test_scripts_help.sh).
add_test(NAME scripts.help_is_safe COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_scripts_help.sh)
set_tests_properties(scripts.help_is_safe PROPERTIES TIMEOUT 300 ENVIRONMENT "FDEM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")

# --version of every executable (tests/scripts/test_version.sh).
set(_fdem_version_exes $<TARGET_FILE:fourier_gen> $<TARGET_FILE:fdem_reduce> $<TARGET_FILE:fdem_metrics>
    $<TARGET_FILE:fdem_case> $<TARGET_FILE:fdem_sweep> $<TARGET_FILE:fdem_study_report>
    $<TARGET_FILE:fdem_group_report>)
if(TARGET liggghts_fdem)
  list(APPEND _fdem_version_exes $<TARGET_FILE:liggghts_fdem>)
endif()
add_test(NAME scripts.version COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_version.sh
         "${PROJECT_VERSION}" "${FDEM_GIT_DESCRIBE}" ${_fdem_version_exes})
set_tests_properties(scripts.version PROPERTIES TIMEOUT 60)

# The figures: the study's gnuplot scripts on synthetic curves, the rotation snapshot's
# crop, the speed-accuracy chart's layout on a committed sweep (needs gnuplot).
add_test(NAME scripts.figure_scripts COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_figure_scripts.sh)
add_test(NAME scripts.snapshot_figure COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_snapshot_figure.sh)
set_tests_properties(scripts.figure_scripts scripts.snapshot_figure PROPERTIES TIMEOUT 120
  ENVIRONMENT "FDEM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
add_test(NAME scripts.speed_accuracy_chart COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_speed_accuracy_chart.sh)
set_tests_properties(scripts.speed_accuracy_chart PROPERTIES TIMEOUT 120
  ENVIRONMENT "FDEM_SOURCE_DIR=${PROJECT_SOURCE_DIR};FDEM_BUILD_DIR=${PROJECT_BINARY_DIR}")

# The documentation: docs/README.md indexes every page, every link resolves.
add_test(NAME scripts.docs_index COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_docs_index.sh)
set_tests_properties(scripts.docs_index PROPERTIES TIMEOUT 60 ENVIRONMENT "FDEM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")

# LIGGGHTS runs of seconds (label plugin: one at a time, tests/suite).
if(TARGET liggghts_fdem)
  add_test(NAME scripts.liggghts_fdem_help COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_liggghts_fdem_help.sh)
  set_tests_properties(scripts.liggghts_fdem_help PROPERTIES LABELS plugin RUN_SERIAL TRUE TIMEOUT 60
    ENVIRONMENT "LIGGGHTS_FDEM=$<TARGET_FILE:liggghts_fdem>;FDEM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  add_test(NAME scripts.run_from_anywhere COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_run_from_anywhere.sh)
  set_tests_properties(scripts.run_from_anywhere PROPERTIES LABELS plugin RUN_SERIAL TRUE TIMEOUT 300
    ENVIRONMENT "FOURIER_GEN=$<TARGET_FILE:fourier_gen>;LIGGGHTS_FDEM=$<TARGET_FILE:liggghts_fdem>;FDEM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  add_test(NAME scripts.readable_log COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_readable_log.sh)
  set_tests_properties(scripts.readable_log PROPERTIES LABELS plugin RUN_SERIAL TRUE TIMEOUT 300
    ENVIRONMENT "FOURIER_GEN=$<TARGET_FILE:fourier_gen>;LIGGGHTS_FDEM=$<TARGET_FILE:liggghts_fdem>;FDEM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  add_test(NAME scripts.servo_pressure COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_servo_pressure.sh)
  set_tests_properties(scripts.servo_pressure PROPERTIES LABELS plugin RUN_SERIAL TRUE TIMEOUT 300
    ENVIRONMENT "FOURIER_GEN=$<TARGET_FILE:fourier_gen>;LIGGGHTS_FDEM=$<TARGET_FILE:liggghts_fdem>;FDEM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  add_test(NAME scripts.install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh)
  set_tests_properties(scripts.install PROPERTIES LABELS plugin RUN_SERIAL TRUE TIMEOUT 300
    ENVIRONMENT "CMAKE_COMMAND=${CMAKE_COMMAND};FDEM_BUILD_DIR=${PROJECT_BINARY_DIR}")
endif()
