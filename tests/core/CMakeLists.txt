add_executable(core_tests
  test_fixed.cpp
  test_motion_mix.cpp
  test_joint_curves.cpp
  test_reference_match.cpp
  test_allocations.cpp
  test_natural.cpp
  test_normalise.cpp
  test_smoothing.cpp
  test_mix_filter.cpp
  test_joint_map.cpp
  test_anatomical_clamp.cpp
  test_distal_coupling.cpp
  test_distance_search.cpp
  test_gestures.cpp)
target_link_libraries(core_tests PRIVATE glovebridge_core glovebridge_model glovebridge_reference
                      glovebridge_recording glovebridge_counting_new GTest::gtest_main)
target_compile_definitions(core_tests PRIVATE
  GLOVEBRIDGE_DATA_DIR="${GLOVEBRIDGE_SHARED_DIR}/data/west-hogan-r2g")
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)

# The core library must not reach for the heap, exceptions, RTTI or the OS.
add_test(NAME core_is_pure
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_core_purity.sh
          $<TARGET_FILE:glovebridge_core> ${CMAKE_SOURCE_DIR}/firmware/core)
