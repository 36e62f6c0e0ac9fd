# hal/common: the small interfaces and the board-file parser (owned by the core team).
# hal/inputs: glove sources; hal/outputs: pose sinks. Each adds itself when present.
add_subdirectory(common)
foreach(part inputs outputs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
