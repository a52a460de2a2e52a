# One CMakeLists per component; each adds its own tests (GoogleTest executables; fuzz and
# scripts: shell scripts run by CTest).
foreach(dir core gen plugin postproc verification fuzz scripts suite)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
