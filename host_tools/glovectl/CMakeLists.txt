# glovectl: one CLI11 program, one cmd_<name>.cpp per subcommand. The fitting
# and evaluation libraries live beside it in host_tools/.
find_package(CLI11 CONFIG REQUIRED)
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../fitting ${CMAKE_CURRENT_BINARY_DIR}/fitting)
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../evaluation ${CMAKE_CURRENT_BINARY_DIR}/evaluation)

set(GLOVECTL_SOURCES
  main.cpp
  fit_cli.cpp
  cmd_fit.cpp
  cmd_eval.cpp
  cmd_calibrate.cpp
  cmd_convert.cpp
  cmd_response.cpp
  recording_writer.cpp)
set(GLOVECTL_LIBRARIES glovebridge_fitting glovebridge_evaluation glovebridge_model glovebridge_files
                       glovebridge_hal_common CLI11::CLI11)

# Other parts append their cmd_<name>.cpp to GLOVECTL_SOURCES (and libraries to
# GLOVECTL_LIBRARIES) in a .cmake file they own.
foreach(part inputs outputs view)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake)
  endif()
endforeach()

add_executable(glovectl ${GLOVECTL_SOURCES})
target_include_directories(glovectl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glovectl PRIVATE ${GLOVECTL_LIBRARIES})
if(GLOVECTL_HAVE_VIEW)
  target_compile_definitions(glovectl PRIVATE GLOVECTL_HAVE_VIEW)
endif()
install(TARGETS glovectl RUNTIME DESTINATION bin)
