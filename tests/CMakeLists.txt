# One CMakeLists per component; each adds its own GoogleTest executables.
foreach(dir core gen plugin postproc verification)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
