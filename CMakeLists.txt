cmake_minimum_required(VERSION 3.18)
project(FourierDEM VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(FDEM_BUILD_PLUGIN "Build the LIGGGHTS plugin driver (needs libliggghts-dev, MPI)" ON)
option(FDEM_BUILD_TESTS "Build the GoogleTest suite" ON)
# tests/sanitize.sh: AddressSanitizer + UndefinedBehaviorSanitizer on every target, with
# FDEM_BUILD_PLUGIN=OFF (libliggghts and Open MPI are not instrumented).
option(FDEM_SANITIZE "Build with -fsanitize=address,undefined (see tests/sanitize.sh)" OFF)
if(FDEM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every dependency comes from Debian's packages; nothing is downloaded.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(CGAL REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOImage IOXML
             FiltersCore FiltersGeneral ImagingCore)

set(FDEM_VERSION_STRING "${PROJECT_VERSION}")
# --version of every executable: the project version and, when configured in a git
# checkout, `git describe` of that moment (reconfigure to refresh it).
set(FDEM_GIT_DESCRIBE "")
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS "${PROJECT_SOURCE_DIR}/.git")
  execute_process(COMMAND "${GIT_EXECUTABLE}" describe --always --dirty --tags
                  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" OUTPUT_VARIABLE FDEM_GIT_DESCRIBE
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE _fdem_git_rc)
  if(NOT _fdem_git_rc EQUAL 0)
    set(FDEM_GIT_DESCRIBE "")
  endif()
endif()
# Install layout (cmake --install BUILD --prefix PREFIX): executables in PREFIX/bin, the
# input scripts in PREFIX/share/fourierdem/input_scripts; liggghts_fdem finds the latter
# from its own location (docs/liggghts_fdem.md), so the prefix may be moved.
include(GNUInstallDirs)
set(FDEM_INSTALL_SCRIPTS_DIR "${CMAKE_INSTALL_DATADIR}/fourierdem/input_scripts")
file(RELATIVE_PATH FDEM_SCRIPTS_FROM_BIN "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${FDEM_INSTALL_SCRIPTS_DIR}")
configure_file(cmake/fdem_version.h.in "${PROJECT_BINARY_DIR}/generated/fdem_version.h" @ONLY)
include_directories("${PROJECT_BINARY_DIR}/generated")

add_subdirectory(core)
add_subdirectory(fourier_gen)
if(FDEM_BUILD_PLUGIN)
  add_subdirectory(liggghts_plugin)
endif()
add_subdirectory(postproc)
add_subdirectory(bench)

install(TARGETS fourier_gen fdem_reduce fdem_metrics fdem_case fdem_sweep fdem_study_report fdem_group_report
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(FDEM_BUILD_PLUGIN)
  install(TARGETS liggghts_fdem RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(DIRECTORY input_scripts/ DESTINATION ${FDEM_INSTALL_SCRIPTS_DIR} FILES_MATCHING PATTERN "in.*")
install(DIRECTORY postproc/figures/ DESTINATION ${CMAKE_INSTALL_DATADIR}/fourierdem/figures FILES_MATCHING PATTERN "*.gp")

if(FDEM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
