cmake_minimum_required(VERSION 3.25)
project(odori VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: the fit and the replay are numeric hot loops.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ODORI_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ODORI_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(ODORI_SANITIZE "Build every target with ASan + UBSan (clang or gcc; scripts/sanitize.sh)" OFF)
option(ODORI_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang only; implies ODORI_SANITIZE)" OFF)

# Every dependency is a Debian 12 package (scripts/setup.sh installs them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(mujoco 2.2.2 REQUIRED)
find_package(Ceres 2.1 REQUIRED)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

# Warnings for project code only, carried by an INTERFACE target.
add_library(odori_warnings INTERFACE)
target_compile_options(odori_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)

# Every library and program finds sources by "folder/file.h" from src/ or the root.
set(ODORI_SOURCE_ROOT ${CMAKE_CURRENT_SOURCE_DIR})
add_compile_definitions(ODORI_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# Sanitizers (issue 15): set before any target so every library, program and
# test is instrumented. ODORI_FUZZ adds libFuzzer's coverage instrumentation
# (fuzzer-no-link) to all project code; only the harnesses link the fuzzer.
if(ODORI_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ODORI_FUZZ=ON needs clang (CC=clang CXX=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(ODORI_SANITIZE OR ODORI_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# One library target per folder, in dependency order (DESIGN.md §2).
foreach(dir src/spline src/signal src/robot src/motion src/fit src/sim render src/experiment src/cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

if(ODORI_BUILD_TESTS)
  find_package(GTest 1.12 REQUIRED)
  include(GoogleTest)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ODORI_BUILD_BENCH)
  find_package(benchmark 1.7 REQUIRED)
  add_subdirectory(bench)
endif()
