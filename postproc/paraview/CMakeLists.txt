# fdem_paraview: the project's VTK output, over VTK's own XML writers: the atomic .vtp
# writer (fourier_gen's figures and packing previews) and the ParaView series of a run,
# its grains and contact network as PolyData with their .pvd collections (fix fdem/vtk of
# the plugin, the study's series). LIGGGHTS-free; unit-tested in tests/postproc.
add_library(fdem_paraview STATIC vtp_file.cpp paraview_series.cpp)
target_include_directories(fdem_paraview PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fdem_paraview PUBLIC fdem_core ${VTK_LIBRARIES})
target_compile_options(fdem_paraview PRIVATE -Wall -Wextra)
vtk_module_autoinit(TARGETS fdem_paraview MODULES ${VTK_LIBRARIES})
