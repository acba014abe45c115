cmake_minimum_required(VERSION 3.22)
project(fovx VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type (Release or Debug)" FORCE)
endif()

option(FOVX_WERROR "Treat compiler warnings as errors" OFF)
option(FOVX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FOVX_BUILD_TESTS "Build the test suite" ON)
# The sanitizer build leaves the benchmarks out (tools/build asan): they measure, the suite tests, and
# their nine programs were a tenth of that build's compile time.
option(FOVX_BUILD_BENCH "Build the benchmark programs of tools/bench" ON)
option(FOVX_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang only) instead of the test suite" OFF)

# Warnings and sanitizers apply to our own targets only, never to the Debian libraries (their headers
# are included as system headers). The conversions a certifier asks about are errors too: an implicit
# narrowing, a change of sign, a shadowed name, a C-style cast.
add_library(fovx_options INTERFACE)
target_compile_options(fovx_options INTERFACE -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow -Wold-style-cast)
if(FOVX_WERROR)
  target_compile_options(fovx_options INTERFACE -Werror)
endif()
if(FOVX_SANITIZE)
  # -O1: Eigen and the simulator at -O0 make the sanitized tests ten times slower. GCC 12 reports
  # -Wmaybe-uninitialized false positives inside libstdc++'s <regex> at -O1 with the sanitizers; the
  # release build keeps that warning.
  # GCC leaves float-cast-overflow (a double beyond int cast to int) out of "undefined"; clang has it.
  target_compile_options(fovx_options INTERFACE -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
                                           -fno-omit-frame-pointer -O1 -Wno-maybe-uninitialized)
  target_link_options(fovx_options INTERFACE -fsanitize=address,undefined,float-cast-overflow)
endif()

if(FOVX_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FOVX_FUZZ needs clang (libFuzzer); configure with CXX=clang++-14")
  endif()
  # The library is instrumented for coverage-guided fuzzing; each harness links libFuzzer's main.
  target_compile_options(fovx_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                                           -fno-omit-frame-pointer -O1)
  target_link_options(fovx_options INTERFACE -fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(octomap REQUIRED)
find_package(GeographicLib REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
include(cmake/rosbag.cmake)

include(GNUInstallDirs)
add_subdirectory(src)

if(FOVX_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
  return()
endif()

include(cmake/install.cmake)
if(FOVX_BUILD_BENCH)
  add_subdirectory(tools/bench)
endif()

if(FOVX_BUILD_TESTS)
  find_package(Catch2 2.13 REQUIRED)
  find_package(rapidcheck REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
