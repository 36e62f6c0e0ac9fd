add_executable(bridge_tests test_pipeline.cpp test_views.cpp test_method_override.cpp
                            test_default_simulation.cpp test_loud_once.cpp test_model_loader.cpp
                            test_service_notify.cpp test_two_hands.cpp test_user_calibration.cpp
                            test_board_io.cpp test_factories.cpp test_terminal_watch.cpp)
target_compile_definitions(bridge_tests PRIVATE GLOVEBRIDGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           GLOVEBRIDGE_BRIDGE_EXE="$<TARGET_FILE:glovebridge>")
# The service tests start the real program.
add_dependencies(bridge_tests glovebridge)
target_link_libraries(bridge_tests PRIVATE glovebridge_bridge glovebridge_evaluation
                      nlohmann_json::nlohmann_json GTest::gtest_main util)
find_package(nlohmann_json REQUIRED)
gtest_discover_tests(bridge_tests DISCOVERY_TIMEOUT 60)

# The whole frame with every sink (frame_rig.*, shared with benchmarks/): its own
# binary, because it replaces the global operator new to count allocations.
if(TARGET glovebridge_hal_outputs)
  add_library(glovebridge_frame_rig STATIC frame_rig.cpp)
  target_include_directories(glovebridge_frame_rig PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(glovebridge_frame_rig PUBLIC glovebridge_bridge)
  add_executable(bridge_allocation_tests test_frame_allocations.cpp)
  target_link_libraries(bridge_allocation_tests PRIVATE glovebridge_frame_rig glovebridge_counting_new
                        GTest::gtest_main)
  gtest_discover_tests(bridge_allocation_tests DISCOVERY_TIMEOUT 60)
endif()

# The main job end to end: the real binary on the sim board.
add_test(NAME bridge_main_job
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_main_job.sh $<TARGET_FILE:glovebridge>
          ${CMAKE_SOURCE_DIR}/boards/sim.board ${GLOVEBRIDGE_SHARED_DIR}/data/west-hogan-r2g)

# The live view in a real terminal: the real binary inside tmux at 80x24, 120x40,
# 200x50 and resized while running, one and two hands, TERM=dumb (about 10 s).
add_test(NAME bridge_live_view_tmux
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/live_view_tmux.sh $<TARGET_FILE:glovebridge>
          ${CMAKE_SOURCE_DIR}/boards ${CMAKE_CURRENT_BINARY_DIR}/live-view-tmux)
set_tests_properties(bridge_live_view_tmux PROPERTIES TIMEOUT 300)

# Two gloves, one bridge: unplugging the left glove never stalls the right
# (the real binary, two simulated DG5 serial gloves on ptys; about 15 s).
if(TARGET glovebridge-sim-serial-glove)
  add_test(NAME bridge_two_hands_unplug
    COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/two_hands_unplug.py $<TARGET_FILE:glovebridge>
            $<TARGET_FILE:glovebridge-sim-serial-glove> ${CMAKE_CURRENT_BINARY_DIR}/two-hands)
  set_tests_properties(bridge_two_hands_unplug PROPERTIES TIMEOUT 400)
endif()

# The registry of parts (hal/part_registry.hpp) replaced the build switches
# GLOVEBRIDGE_HAVE_INPUTS/_OUTPUTS/_WEB: nothing defines them any more, so code
# still testing one would be compiled out without a word. This fails instead,
# naming FILE:LINE.
add_test(NAME bridge_no_dead_build_switches
  COMMAND bash -c "! grep -rnE 'GLOVEBRIDGE_HAVE_(INPUTS|OUTPUTS|WEB)' firmware hal host_tools sim tests benchmarks --include=*.cpp --include=*.hpp"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
