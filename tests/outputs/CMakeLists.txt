# tests/outputs: the sinks' encoders, write policies and simulator stand-ins.
add_executable(outputs_tests
  test_fd_writer.cpp
  test_usb_gadget.cpp
  test_gadget_board.cpp
  test_finger_curl.cpp
  test_wire_units.cpp
  test_hid_report.cpp
  test_hid_sink.cpp
  test_can_codec.cpp
  test_can_sink.cpp
  test_opengloves.cpp)
target_link_libraries(outputs_tests PRIVATE glovebridge_hal_outputs GTest::gtest_main util)
target_compile_definitions(outputs_tests PRIVATE GLOVEBRIDGE_BOARDS_DIR="${PROJECT_SOURCE_DIR}/boards")
gtest_discover_tests(outputs_tests TEST_PREFIX "outputs." DISCOVERY_TIMEOUT 30)

# The DBC against the encoder, through an independent decoder (canmatrix).
add_executable(outputs_can_dbc_gen can_dbc_gen.cpp)
target_link_libraries(outputs_can_dbc_gen PRIVATE glovebridge_hal_outputs)
add_test(NAME outputs.can_dbc_canmatrix
         COMMAND ${CMAKE_COMMAND} -DGEN=$<TARGET_FILE:outputs_can_dbc_gen>
                 -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/can_dbc_check.py
                 -DDBC=${GLOVEBRIDGE_DBC} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/dbc
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_dbc_check.cmake)

# can-utils' own log2asc must read the candump logs the sink writes (classic and FD).
find_program(LOG2ASC log2asc)
if(LOG2ASC)
  add_test(NAME outputs.candump_log2asc
           COMMAND sh -c "${LOG2ASC} -I dbc/classic.log vcan0 | grep -c ' Rx ' | grep -qx 960 && ${LOG2ASC} -I dbc/fd.log vcan0 | grep -c 'CANFD' | grep -qx 128"
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(outputs.candump_log2asc PROPERTIES DEPENDS outputs.can_dbc_canmatrix)
endif()

# The real glovectl hid/can subcommands, in a glovectl of their own, driven
# end to end with glovebridge-emit by a POSIX shell script.
find_package(CLI11 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HIDAPI_HIDRAW REQUIRED IMPORTED_TARGET hidapi-hidraw)
add_executable(glovectl_outputs glovectl_outputs_main.cpp
  ${PROJECT_SOURCE_DIR}/host_tools/glovectl/cmd_hid.cpp
  ${PROJECT_SOURCE_DIR}/host_tools/glovectl/cmd_can.cpp
  ${PROJECT_SOURCE_DIR}/host_tools/glovectl/pose_print.cpp)
target_link_libraries(glovectl_outputs PRIVATE glovebridge_hal_outputs CLI11::CLI11 PkgConfig::HIDAPI_HIDRAW)
target_include_directories(glovectl_outputs PRIVATE ${PROJECT_SOURCE_DIR}/host_tools/glovectl)
add_test(NAME outputs.cli_roundtrip
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_roundtrip.sh $<TARGET_FILE:glovebridge-emit>
                 $<TARGET_FILE:glovectl_outputs> $<TARGET_FILE:glovebridge-gadget>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli)

# The VM joystick test's matcher, checked on the host under busybox awk (the
# guest's awk) with reads made from the emitter's real poses. Awk logic, so not
# in a cross build (the emitter there is an ARM program the script cannot start).
find_program(BUSYBOX busybox)
if(BUSYBOX AND NOT CMAKE_CROSSCOMPILING)
  add_test(NAME outputs.joystick_matcher
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/joystick_matcher.sh
                   $<TARGET_FILE:glovebridge-emit> ${CMAKE_CURRENT_BINARY_DIR}/joystick)
endif()

# The VM and image tests' OpenGloves matcher (tests/vm/guest/opengloves.awk) on the
# real bridge's lines from a PTY, and on those lines damaged; under mawk, the
# image's awk (and busybox awk). Not in a cross build (the bridge there is an
# ARM program).
find_program(MAWK mawk)
if(MAWK AND NOT CMAKE_CROSSCOMPILING)
  add_test(NAME outputs.opengloves_matcher
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/opengloves_matcher.sh
                   $<TARGET_FILE:glovebridge> ${CMAKE_CURRENT_BINARY_DIR}/og_matcher)
endif()
