# Fuzz harness (docs/reliability.md, "Fuzz harness"): fdem_fuzz writes seed inputs and
# deterministic mutations; tests/fuzz/run.sh feeds them to every reader. CTest runs it
# for ~45 s (label fuzz; 13 readers); failing inputs are kept in <build>/tests/fuzz/failures/.
find_package(PNG REQUIRED)
add_executable(fdem_fuzz fdem_fuzz.cpp)
# fdem_plugin_math: the settings check of fdem/check_settings (liggghts_plugin/run_settings.h).
target_link_libraries(fdem_fuzz PRIVATE fdem_core fdem_plugin_math PNG::PNG)
target_compile_options(fdem_fuzz PRIVATE -Wall -Wextra)

add_test(NAME fuzz.readers
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run.sh 45 ${PROJECT_BINARY_DIR})
set_tests_properties(fuzz.readers PROPERTIES LABELS fuzz TIMEOUT 300
                     ENVIRONMENT "FUZZ_OUT=${CMAKE_CURRENT_BINARY_DIR}/failures")
