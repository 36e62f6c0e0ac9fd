# tests/model: firmware/model, the double model (model files, their parser and
# writer) and its compilation into the fixed-point core model. The models are
# the core suite's (tests/core/test_models.hpp).
add_executable(model_tests test_model_file.cpp test_compile.cpp test_eq4.cpp test_number_parse.cpp
                           test_atomic_file.cpp)
target_include_directories(model_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../core)
target_link_libraries(model_tests PRIVATE glovebridge_model glovebridge_core glovebridge_files
                      GTest::gtest_main)
gtest_discover_tests(model_tests DISCOVERY_TIMEOUT 60)
