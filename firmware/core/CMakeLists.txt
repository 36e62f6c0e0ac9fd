# The estimator core: pure C++20, no heap, no exceptions, no RTTI, no OS or I/O
# header. It is the part that could be handed to a microcontroller. One step per
# file (docs/ARCHITECTURE.md has the order).
# The paper's methods (eqs. 1-8): left out of a natural-only build
# (GLOVEBRIDGE_PAPER_METHODS 0, core/capacity.hpp; firmware/mcu sets it), whose
# model has no room for their coefficients.
set(glovebridge_core_paper_sources src/baseline.cpp src/joint_curves.cpp src/distal_coupling.cpp)
if(DEFINED GLOVEBRIDGE_PAPER_METHODS AND NOT GLOVEBRIDGE_PAPER_METHODS)
  set(glovebridge_core_paper_sources "")
endif()
add_library(glovebridge_core STATIC
  ${glovebridge_core_paper_sources}
  src/distance_search.cpp
  src/distance_search_prepare.cpp
  src/estimator.cpp
  src/gestures.cpp
  src/exp_fixed.cpp
  src/joint_map.cpp
  src/mix_filter.cpp
  src/motion_mix.cpp
  src/normalise.cpp
  src/smoothing.cpp)

# The estimator is always optimised at -O3 in a release build, also where the rest
# of the tree is built at -O2 (the ARM packages, cmake/presets/cross.json): the
# instruction counts of docs/PERFORMANCE.md are for -O3, and the core is what runs
# every frame. (GCC takes the last -O, and target options follow the build type's.)
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  target_compile_options(glovebridge_core PRIVATE -O3)
endif()

# The distance search's coarse-pass backend (src/coarse_pass.hpp): one file per
# architecture under src/search_backend/, chosen here rather than by an #if in
# the search. auto: SSE2 on x86-64, GCC's generic vectors (NEON) on aarch64,
# SIMD32 (SSUB16/SMLAD, no NEON) on 32-bit ARM, plain C++ everywhere else (a
# target built without the coarse pass, GLOVEBRIDGE_COARSE_SEARCH 0 as the
# Cortex-M4 image, compiles it to nothing). vector or portable on x86-64 run
# those there, with the same results.
set(GLOVEBRIDGE_CORE_SEARCH_BACKEND auto CACHE STRING
    "The distance search's coarse-pass backend: auto, sse2, vector, simd32 or portable")
set_property(CACHE GLOVEBRIDGE_CORE_SEARCH_BACKEND PROPERTY STRINGS auto sse2 vector simd32
                                                                   portable)
set(search_backend ${GLOVEBRIDGE_CORE_SEARCH_BACKEND})
if(search_backend STREQUAL "auto")
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
    set(search_backend sse2)
  elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64)$")
    set(search_backend vector)
  elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(arm|cortex-m4)")
    set(search_backend simd32)
  else()
    set(search_backend portable)
  endif()
endif()
if(NOT search_backend MATCHES "^(sse2|vector|simd32|portable)$")
  message(FATAL_ERROR "GLOVEBRIDGE_CORE_SEARCH_BACKEND: no backend '${search_backend}' "
                      "(auto, sse2, vector, simd32 or portable)")
endif()
target_sources(glovebridge_core PRIVATE src/search_backend/coarse_pass_${search_backend}.cpp)
message(STATUS "glovebridge_core: distance search backend ${search_backend}")

target_include_directories(glovebridge_core PUBLIC include)
target_compile_options(glovebridge_core PRIVATE -fno-exceptions -fno-rtti)
