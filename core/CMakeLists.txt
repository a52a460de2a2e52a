# fdem_core: the LIGGGHTS-free maths shared by fourier_gen, liggghts_plugin and postproc.
# One header + source per concept; new files are picked up by the glob.
file(GLOB FDEM_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(fdem_core STATIC ${FDEM_CORE_SOURCES})
target_include_directories(fdem_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(fdem_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt)
target_compile_options(fdem_core PRIVATE -Wall -Wextra)
