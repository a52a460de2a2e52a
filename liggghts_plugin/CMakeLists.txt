# liggghts_fdem: Debian's libliggghts plus the project's styles (fdem/...).
# The executable lands in <build>/liggghts_plugin/liggghts_fdem.
#
# Compile only against the installed 3.8.0 headers, with the defines the library was
# built with (LAMMPS_VTK, LAMMPS_JPEG); never SUPERQUADRIC_ACTIVE_FLAG or
# NONSPHERICAL_ACTIVE_FLAG, which change class layouts (docs/liggghts_facts.md "Building
# against the packaged library").
find_package(MPI REQUIRED COMPONENTS CXX)
find_path(LIGGGHTS_INCLUDE_DIR lammps.h PATHS /usr/include/liggghts NO_DEFAULT_PATH REQUIRED)
find_library(LIGGGHTS_LIBRARY NAMES liggghts REQUIRED)

# LIGGGHTS-free helpers of the plugin (unit-tested without LIGGGHTS; sources in plugin_math.cmake).
include(plugin_math.cmake)
fdem_add_plugin_math()

# Every style file: adapters over core/ that need LIGGGHTS.
add_library(fdem_styles STATIC
  style_registration.cpp
  body_access.cpp
  grain_integrators.cpp
  grain_spheres.cpp
  multisphere_bodies.cpp
  contact_gather.cpp
  sphere_body_centres.cpp
  style_timer.cpp
  call_core.cpp
  micro_style_args.cpp
  fdem_insert.cpp
  fdem_integrator.cpp
  fdem_restart_file.cpp
  fdem_run_blocks.cpp
  fdem_check_settings.cpp
  fix_fdem_packing.cpp
  fix_fdem_biaxial.cpp
  fix_fdem_corner_ghost_reset.cpp
  fix_fdem_neighbor_trigger.cpp
  fdem_neighbor.cpp
  fix_fdem_damping.cpp
  fix_fdem_nve_disc.cpp
  fix_fdem_rigid2d.cpp
  fix_fdem_csv.cpp
  compute_fdem_stress.cpp
  compute_fdem_stress_virial.cpp
  compute_fdem_dtcrit.cpp
  compute_fdem_micro.cpp
  fix_fdem_rotation.cpp
  fix_fdem_dump.cpp
  fix_fdem_vtk.cpp
  fix_fdem_restart.cpp
  fix_fdem_quasistatic.cpp
  pair_gran_fdem.cpp
  liggghts_internals.cpp)
target_include_directories(fdem_styles PUBLIC ${LIGGGHTS_INCLUDE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(fdem_styles PUBLIC LAMMPS_VTK LAMMPS_JPEG)
# The packaged headers of the granular pair styles include generated lists they do not ship.
target_include_directories(fdem_styles PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/liggghts_generated)
# fix fdem/vtk assembles and writes its PolyData with fdem_paraview (postproc/paraview/,
# VTK 9.1: the VTK libliggghts itself links).
target_link_libraries(fdem_styles PUBLIC fdem_plugin_math fdem_core fdem_paraview ${LIGGGHTS_LIBRARY} MPI::MPI_CXX)
# LIGGGHTS headers are noisy; keep warnings for our code only where they help.
target_compile_options(fdem_styles PRIVATE -Wall -Wno-unused-parameter -Wno-deprecated-declarations)

add_executable(liggghts_fdem main.cpp driver_options.cpp)
target_link_libraries(liggghts_fdem PRIVATE fdem_styles)
# liggghts_interposed.cpp replaces a few functions of libliggghts (see there): linked into
# the executable itself, so that none of them can be left out.
target_sources(liggghts_fdem PRIVATE liggghts_interposed.cpp)
target_include_directories(liggghts_fdem PRIVATE ${LIGGGHTS_INCLUDE_DIR})
target_link_libraries(liggghts_fdem PRIVATE ${CMAKE_DL_LIBS})
