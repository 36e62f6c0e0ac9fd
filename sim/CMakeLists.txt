# sim/motion: synthetic and recorded hand motion through the sensor model (core team).
# Other folders here are simulator stand-ins for hardware, each adding itself.
file(GLOB children LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT children)
list(REMOVE_ITEM children motion)
add_subdirectory(motion)
foreach(child ${children})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${child}/CMakeLists.txt)
    add_subdirectory(${child})
  endif()
endforeach()
