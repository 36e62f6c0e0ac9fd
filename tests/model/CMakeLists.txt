# tests/model: firmware/model, the double model (model files, their parser and
# writer) and its compilation into the fixed-point core model. The models are
# the core suite's (tests/core/test_models.hpp).
add_executable(model_tests test_model_file.cpp test_compile.cpp test_eq4.cpp test_number_parse.cpp)
# The atomic-file test forks a writer that runs as another user. Under qemu-user
# (the cross builds' test runner, 20-cross) the forked child hangs before its
# first system call (qemu-aarch64-static 7.2, seen with strace), so it runs in
# the native plain and sanitizer builds only.
if(NOT CMAKE_CROSSCOMPILING)
  target_sources(model_tests PRIVATE test_atomic_file.cpp)
endif()
target_include_directories(model_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../core)
target_link_libraries(model_tests PRIVATE glovebridge_model glovebridge_core glovebridge_files
                      GTest::gtest_main)
gtest_discover_tests(model_tests DISCOVERY_TIMEOUT 60)
