# fdem_core: the LIGGGHTS-free maths shared by fourier_gen, liggghts_plugin and postproc.
# One header + source per concept; new files are picked up by the glob.
file(GLOB FDEM_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The exact overlap test needs CGAL's exact kernel, the polygon kernel CGAL's exact linear
# programming, the convex hull CGAL's exact predicates: compiled on their own, so that
# CGAL's flags (-frounding-math) stay off the other sources; consumers only link GMP/MPFR.
list(FILTER FDEM_CORE_SOURCES EXCLUDE REGEX "/(overlap_check|polygon_kernel|convex_hull)\\.cpp$")
add_library(fdem_core_exact STATIC ${CMAKE_CURRENT_SOURCE_DIR}/overlap_check.cpp
            ${CMAKE_CURRENT_SOURCE_DIR}/polygon_kernel.cpp ${CMAKE_CURRENT_SOURCE_DIR}/convex_hull.cpp)
target_include_directories(fdem_core_exact PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(fdem_core_exact PUBLIC Eigen3::Eigen fmt::fmt PRIVATE CGAL::CGAL)
target_compile_options(fdem_core_exact PRIVATE -Wall -Wextra)

add_library(fdem_core STATIC ${FDEM_CORE_SOURCES})
target_include_directories(fdem_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(fdem_core PUBLIC fdem_core_exact Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt)
target_compile_options(fdem_core PRIVATE -Wall -Wextra)
# The vector test of the list build must round as the one-at-a-time test (and LAMMPS)
# does: no fused multiply-adds (core/binned_pair_search.cpp).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/binned_pair_search.cpp PROPERTIES
                            COMPILE_OPTIONS -ffp-contract=off)
