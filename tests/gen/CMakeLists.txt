# One GoogleTest executable per test_*.cpp file, linked with fdem_gen. Every test binary
# gets FOURIER_GEN_EXE, the path of the fourier_gen executable, for CLI tests:
#   std::system((std::string(FOURIER_GEN_EXE) + " shape ...").c_str());
file(GLOB FDEM_GEN_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${FDEM_GEN_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(gen_${name} ${src})
  target_link_libraries(gen_${name} PRIVATE fdem_gen GTest::gtest_main)
  target_compile_definitions(gen_${name} PRIVATE FOURIER_GEN_EXE="$<TARGET_FILE:fourier_gen>")
  add_dependencies(gen_${name} fourier_gen)
  gtest_discover_tests(gen_${name} DISCOVERY_TIMEOUT 60)
endforeach()
