# sipline — motions whose constraints hold at every instant.
# Layers (an arrow means "may include"): taylor <- bspline <- sip ; dynamics <- sip ;
# sip <- simulate (optional, with MuJoCo).
cmake_minimum_required(VERSION 3.22)
project(sipline VERSION 0.1.0 DESCRIPTION "Continuous-constraint motion planning with Taylor models" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SIPLINE_BUILD_TESTS "Build the unit tests" ON)
option(SIPLINE_BUILD_BENCH "Build the benchmarks" ON)
option(SIPLINE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
include(SiplineHelpers)

if(SIPLINE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # -O1, as AddressSanitizer's documentation advises, and line tables only (-g1: what its stack
  # traces print): these come after the build type's -O2 -g and win. The largest test file
  # (taylor_model_n_test.cpp) then compiles in 99 s of CPU, against 147 s at -O2 -g1 and 220 s
  # (2.7 GB) at -O2 -g.
  if(NOT CMAKE_BUILD_TYPE STREQUAL "Debug")
    add_compile_options(-O1 -g1)
    # The test executables' own sources at -O0: they are more than half of this build's compile
    # time, -O0 compiles them 2-2.5x faster and the sanitizers check unoptimised code at least as
    # closely; the layers they test stay at -O1.
    set(_sipline_test_options -O0)
  endif()
  add_link_options(-fsanitize=address,undefined)
endif()
# Extra compile options of the test executables' sources (sipline_add_test), after the build
# type's: -O0 in a sanitizer build, none otherwise.
set(SIPLINE_TEST_COMPILE_OPTIONS "${_sipline_test_options}" CACHE STRING
    "Extra compile options of the unit tests' sources (default: -O0 with SIPLINE_SANITIZE)")
# libFuzzer harnesses (tests/fuzz, scripts/fuzz.sh): clang only; every target gets coverage
# instrumentation and ASan/UBSan, the fuzz_<name> binaries link libFuzzer.
option(SIPLINE_FUZZ "Build the libFuzzer harnesses (needs clang++)" OFF)
if(SIPLINE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SIPLINE_FUZZ=ON needs clang (-DCMAKE_CXX_COMPILER=clang++), got ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Layers. Each one is a target sipline::<layer>, installed as its own export set.
set(SIPLINE_COMPONENTS "")
foreach(layer taylor bspline dynamics sip simulate)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt")
    add_subdirectory(${layer})
  endif()
endforeach()

# The browser viewer's page (viewer/: npm ci + esbuild), which `sipline view` fills with a plan.
option(SIPLINE_BUILD_VIEWER "Bundle the browser viewer page (needs node and npm)" ON)
if(SIPLINE_BUILD_VIEWER AND NOT SIPLINE_SANITIZE AND TARGET sipline)
  add_subdirectory(viewer)
endif()

sipline_install_package()

if(SIPLINE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SIPLINE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
# Python bindings (python/, option SIPLINE_PYTHON): after the tests, so pytest registers in ctest.
include(python/SiplinePython.cmake)
