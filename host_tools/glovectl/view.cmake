# glovectl view / record (the web view and recordings). Included by
# host_tools/glovectl/CMakeLists.txt; needs the bridge's web sink (cpp-httplib).
if(TARGET glovebridge_bridge AND GLOVEBRIDGE_HAVE_WEB)
  list(APPEND GLOVECTL_SOURCES ${CMAKE_CURRENT_LIST_DIR}/cmd_view.cpp
       ${CMAKE_CURRENT_LIST_DIR}/cmd_record.cpp
       ${CMAKE_CURRENT_LIST_DIR}/pose_stream.cpp)
  list(APPEND GLOVECTL_LIBRARIES glovebridge_bridge)
  set(GLOVECTL_HAVE_VIEW ON)
endif()
