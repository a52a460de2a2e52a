# fdem_postproc: offline reduction of a run's dumps over the same core functions the
# plugin's computes call; fdem_reduce is its command-line front end.
add_library(fdem_postproc STATIC reduce_dumps.cpp rose_diagram.cpp)
target_include_directories(fdem_postproc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(fdem_postproc PUBLIC fdem_core)
target_compile_options(fdem_postproc PRIVATE -Wall -Wextra)

add_executable(fdem_reduce fdem_reduce.cpp)
target_link_libraries(fdem_reduce PRIVATE fdem_postproc CLI11::CLI11)
# --rose-png draws with postproc/figures/rose_diagram.gp (installed: share/fourierdem/figures).
target_compile_definitions(fdem_reduce PRIVATE FDEM_FIGURE_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/postproc/figures")
add_subdirectory(paraview)
add_subdirectory(study)
add_subdirectory(sweep)

# fdem_metrics: the study's per-case metrics of one or more shear.csv files, as CSV rows.
add_executable(fdem_metrics fdem_metrics.cpp)
target_link_libraries(fdem_metrics PRIVATE fdem_study CLI11::CLI11)
