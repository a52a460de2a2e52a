# fdem_sweep_lib: a knob's speed-accuracy sweep (bench/speed_accuracy.sh) reduced to the
# table, knee and chart data of docs/speed_accuracy.md; fdem_sweep: its CLI.
add_library(fdem_sweep_lib STATIC sweep_cases.cpp equivalence_margin.cpp sweep_summary.cpp
            sweep_report.cpp)
target_include_directories(fdem_sweep_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fdem_sweep_lib PUBLIC fdem_study fdem_core fmt::fmt)
target_compile_options(fdem_sweep_lib PRIVATE -Wall -Wextra)

add_executable(fdem_sweep fdem_sweep.cpp)
target_link_libraries(fdem_sweep PRIVATE fdem_sweep_lib CLI11::CLI11)
target_compile_options(fdem_sweep PRIVATE -Wall -Wextra)
