cmake_minimum_required(VERSION 3.25)
project(flextune VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FLEXTUNE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FLEXTUNE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# Hardening builds (scripts/harden, docs/reliability.md): every target of the
# project, tests included, built with AddressSanitizer + UndefinedBehaviorSanitizer
# and, for the libFuzzer targets of tests/fuzz, with coverage instrumentation.
option(FLEXTUNE_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(FLEXTUNE_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)
if(FLEXTUNE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FLEXTUNE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FLEXTUNE_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
  endif()
  # Coverage for libFuzzer in all code; only the fuzz targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Dependencies: Debian's packages through their CMake packages, never vendored.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6 REQUIRED)
find_package(Boost 1.74 REQUIRED)  # Asio (the sweeps' thread pool) and Beast (the server)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(orocos_kdl 1.4 REQUIRED)  # the rigid-body terms of a URDF's chain (core/src/kdl_chain_arm.cpp)
find_package(urdfdom REQUIRED)         # its URDF parser

# Warnings as errors for the project's own code only.
add_library(flextune_warnings INTERFACE)
target_compile_options(flextune_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion
                       # GCC 12 false positive on std::string concatenation (GCC bug 105329); clang has no such option.
                       $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
                       -Werror)

# Precompiled third-party headers, one set per target (PRIVATE: nothing
# propagates). A server or test file parses Beast, Asio, nlohmann and
# GoogleTest for 10 to 20 s on the CI machine before any of its own code, so
# each target parses them once instead. Only Debian's headers go in.
# scripts/harden turns it on for the clang build. Off by default: the GCC
# build stays the one that shows a missing include, and GCC 12 with these
# headers precompiled gives a false -Warray-bounds on std::string (as in GCC
# bug 105329) in dynamic_identification.cpp.
option(FLEXTUNE_PCH "Precompile the heavy third-party headers of each target" OFF)
set(FLEXTUNE_PCH_CORE <Eigen/Dense>)
set(FLEXTUNE_PCH_API ${FLEXTUNE_PCH_CORE} <nlohmann/json.hpp>)
set(FLEXTUNE_PCH_SERVER ${FLEXTUNE_PCH_API} <boost/beast/core.hpp> <boost/beast/http.hpp> <boost/beast/websocket.hpp>
    <boost/asio/thread_pool.hpp> <spdlog/spdlog.h>)
function(flextune_precompile target)
  if(FLEXTUNE_PCH)
    target_precompile_headers(${target} PRIVATE ${ARGN})
  endif()
endfunction()

add_subdirectory(core)
add_subdirectory(api)
add_subdirectory(server)
add_subdirectory(cli)

if(FLEXTUNE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(FLEXTUNE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
