# fdem_study: reduction of a study folder (one subfolder per case) to metrics, the
# paper's claim checklist, figures and docs/study.md. fdem_study_report: its CLI.
file(GLOB FDEM_STUDY_ALL CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(FDEM_STUDY_LIB_SOURCES ${FDEM_STUDY_ALL})
list(FILTER FDEM_STUDY_LIB_SOURCES EXCLUDE REGEX "/main\\.cpp$")

add_library(fdem_study STATIC ${FDEM_STUDY_LIB_SOURCES})
target_include_directories(fdem_study PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fdem_study PUBLIC fdem_core nlohmann_json::nlohmann_json fmt::fmt)
# The gnuplot scripts are read from the source tree (they are data, not build products).
target_compile_definitions(fdem_study PUBLIC
  FDEM_FIGURE_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/postproc/figures")
target_compile_options(fdem_study PRIVATE -Wall -Wextra)

add_executable(fdem_study_report main.cpp)
target_link_libraries(fdem_study_report PRIVATE fdem_study CLI11::CLI11)
