# Model spec (double precision), model files, compiling into the core's fixed
# point, and the compiled-in default model. Host/Linux code.
set(default_gbm ${CMAKE_CURRENT_SOURCE_DIR}/default/default.gbm)
set(default_cpp ${CMAKE_CURRENT_BINARY_DIR}/default_model_text.cpp)
add_custom_command(
  OUTPUT ${default_cpp}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${default_gbm} -DOUTPUT=${default_cpp}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  DEPENDS ${default_gbm} ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  COMMENT "Embedding the default model")

find_package(ZLIB REQUIRED)
add_library(glovebridge_model STATIC
  src/compile.cpp
  src/default_model.cpp
  src/model_file.cpp
  src/eq4.cpp
  src/eq4_fit.cpp
  src/gesture_config.cpp
  src/method_override.cpp
  src/model_spec.cpp
  src/user_motions.cpp
  ${default_cpp})
target_include_directories(glovebridge_model PUBLIC include)
target_link_libraries(glovebridge_model PUBLIC glovebridge_core PRIVATE glovebridge_files ZLIB::ZLIB)
# Other targets may name the spec alone.
add_library(glovebridge_model_spec ALIAS glovebridge_model)
