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

add_subdirectory(core)
add_subdirectory(fourier_gen)
if(FDEM_BUILD_PLUGIN)
  add_subdirectory(liggghts_plugin)
endif()
add_subdirectory(postproc)

if(FDEM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
