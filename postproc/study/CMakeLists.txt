# fdem_study: reduction of a study folder (one subfolder per case) to metrics, the
# paper's claim checklist, figures and docs/study.md, the batch runner (run_options,
# study_plan, case_attempt, case_restore, study_runner, child_process) and its data
# handling (case_csv, case_record, case_timing, solver_log). fdem_study_report: the
# report's CLI; fdem_case: the runner's (input_scripts/run_study.sh execs it).
file(GLOB FDEM_STUDY_ALL CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(FDEM_STUDY_LIB_SOURCES ${FDEM_STUDY_ALL})
list(FILTER FDEM_STUDY_LIB_SOURCES EXCLUDE REGEX "/(main|fdem_case|fdem_group_report|case_cli_[a-z_]+)\\.cpp$")

add_library(fdem_study STATIC ${FDEM_STUDY_LIB_SOURCES})
target_include_directories(fdem_study PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fdem_study PUBLIC fdem_core fdem_paraview nlohmann_json::nlohmann_json fmt::fmt)
# The gnuplot scripts are read from the source tree (they are data, not build products).
target_compile_definitions(fdem_study PUBLIC
  FDEM_FIGURE_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/postproc/figures")
target_compile_options(fdem_study PRIVATE -Wall -Wextra)

add_executable(fdem_study_report main.cpp)
target_link_libraries(fdem_study_report PRIVATE fdem_study CLI11::CLI11)

# fdem_group_report: the report of a study run from a case list other than the paper's.
add_executable(fdem_group_report fdem_group_report.cpp)
target_link_libraries(fdem_group_report PRIVATE fdem_study CLI11::CLI11)

# fdem_case: main's table of subcommands, each topic's in case_cli_<topic>.cpp.
file(GLOB FDEM_CASE_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/case_cli_*.cpp)
add_executable(fdem_case fdem_case.cpp ${FDEM_CASE_CLI_SOURCES})
target_link_libraries(fdem_case PRIVATE fdem_study CLI11::CLI11)
target_compile_options(fdem_case PRIVATE -Wall -Wextra)
