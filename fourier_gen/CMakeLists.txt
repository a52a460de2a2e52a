# fdem_gen: the generator library (shape, ODEC, Voronoi packing, I/O).
# fourier_gen: a thin CLI over it; each subcommand lives in its own cli_<name>.cpp.
file(GLOB FDEM_GEN_ALL CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(FDEM_GEN_LIB_SOURCES ${FDEM_GEN_ALL})
list(FILTER FDEM_GEN_LIB_SOURCES EXCLUDE REGEX "/(cli_[^/]*|main)\\.cpp$")
set(FDEM_GEN_CLI_SOURCES ${FDEM_GEN_ALL})
list(FILTER FDEM_GEN_CLI_SOURCES INCLUDE REGEX "/(cli_[^/]*|main)\\.cpp$")

add_library(fdem_gen STATIC ${FDEM_GEN_LIB_SOURCES})
target_include_directories(fdem_gen PUBLIC ${PROJECT_SOURCE_DIR})
# libpng (a dependency of libvtk9-dev) validates PNGs before VTK reads them (image_contours.cpp).
find_package(PNG REQUIRED)
# .vtp files are written by fdem_paraview's writer (postproc/paraview/vtp_file.h).
target_link_libraries(fdem_gen PUBLIC fdem_core fdem_paraview CGAL::CGAL ${VTK_LIBRARIES} PRIVATE PNG::PNG)
target_compile_definitions(fdem_gen PUBLIC FDEM_VERSION="${FDEM_VERSION_STRING}")
target_compile_options(fdem_gen PRIVATE -Wall -Wextra)
# The sand presets (sand_presets.cpp): an installed executable reads the copy in
# DATADIR/fourierdem, found from its own folder so that the prefix may be moved; the
# build tree and the tests read the source tree's file.
file(RELATIVE_PATH FDEM_DATA_FROM_BIN "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${CMAKE_INSTALL_DATADIR}/fourierdem")
target_compile_definitions(fdem_gen PRIVATE FDEM_DATA_FROM_BIN="${FDEM_DATA_FROM_BIN}"
                           FDEM_SANDS_SOURCE_FILE="${CMAKE_CURRENT_SOURCE_DIR}/data/sands.json")
install(FILES data/sands.json DESTINATION ${CMAKE_INSTALL_DATADIR}/fourierdem)
vtk_module_autoinit(TARGETS fdem_gen MODULES ${VTK_LIBRARIES})

add_executable(fourier_gen ${FDEM_GEN_CLI_SOURCES})
target_link_libraries(fourier_gen PRIVATE fdem_gen CLI11::CLI11)
