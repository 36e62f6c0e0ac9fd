# tests/scripts: scripts/lib, what the project's shell tools share (the
# command-line reader args.sh), run on its own and through the four tools.
add_test(NAME scripts_args COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_args.sh ${CMAKE_SOURCE_DIR})
