# The web view's server and codec (hal/outputs/src/web_*), over real sockets
# with a plain-socket client that can send broken and hostile requests too
# (raw_http.hpp). The page itself is tested in a real browser by
# scripts/ci.d/40-web.sh (web/test/browser.test.mjs).
if(GLOVEBRIDGE_HAVE_WEB)
  find_package(nlohmann_json REQUIRED)
  add_executable(web_tests test_web_server.cpp test_web_limits.cpp test_web_exposure.cpp
                           test_web_codec.cpp test_web_board.cpp)
  target_link_libraries(web_tests PRIVATE glovebridge_bridge nlohmann_json::nlohmann_json
                        GTest::gtest_main)
  target_include_directories(web_tests PRIVATE ${PROJECT_SOURCE_DIR}/firmware/bridge)
  target_compile_definitions(web_tests PRIVATE GLOVEBRIDGE_TEST_WEB_DIR="${PROJECT_SOURCE_DIR}/web")
  gtest_discover_tests(web_tests DISCOVERY_TIMEOUT 60)
endif()
