# The bridge program: board file -> source -> estimator -> sinks.
find_package(CLI11 REQUIRED)
add_library(glovebridge_bridge STATIC
  board_io.cpp
  factories.cpp
  json_sink.cpp
  live_view.cpp
  pipeline.cpp
  pose_convert.cpp
  source_reporter.cpp)
target_include_directories(glovebridge_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glovebridge_bridge PUBLIC glovebridge_core glovebridge_model
                      glovebridge_hal_common glovebridge_sim_motion)
if(TARGET glovebridge_hal_inputs)
  target_link_libraries(glovebridge_bridge PUBLIC glovebridge_hal_inputs)
  target_compile_definitions(glovebridge_bridge PUBLIC GLOVEBRIDGE_HAVE_INPUTS)
endif()
if(TARGET glovebridge_hal_outputs)
  target_link_libraries(glovebridge_bridge PUBLIC glovebridge_hal_outputs)
  target_compile_definitions(glovebridge_bridge PUBLIC GLOVEBRIDGE_HAVE_OUTPUTS)
endif()

add_executable(glovebridge main.cpp)
target_link_libraries(glovebridge PRIVATE glovebridge_bridge CLI11::CLI11)
install(TARGETS glovebridge RUNTIME DESTINATION bin)
