# fdem_plugin_math: the plugin's LIGGGHTS-free helpers, unit-tested without LIGGGHTS.
# The one list of its sources: liggghts_plugin/CMakeLists.txt adds the library from here,
# and so does tests/plugin/CMakeLists.txt when liggghts_plugin/ is not configured
# (FDEM_BUILD_PLUGIN=OFF, the sanitizer build).
set(FDEM_PLUGIN_MATH_DIR ${CMAKE_CURRENT_LIST_DIR})

function(fdem_add_plugin_math)
  set(sources critical_timestep.cpp box_servo.cpp servo_oscillation.cpp run_settings.cpp sample_values.cpp
      restart_seal.cpp block_log_filter.cpp diverted_stream.cpp)
  list(TRANSFORM sources PREPEND ${FDEM_PLUGIN_MATH_DIR}/)
  add_library(fdem_plugin_math STATIC ${sources})
  target_link_libraries(fdem_plugin_math PUBLIC fdem_core)
  target_include_directories(fdem_plugin_math PUBLIC ${FDEM_PLUGIN_MATH_DIR}/..)
endfunction()
