cmake_minimum_required(VERSION 3.24)
project(RLToolkit VERSION 0.1.0 DESCRIPTION "A C++20 toolkit for teaching reinforcement learning and planning"
  LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(RL_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RL_BUILD_LESSONS "Build the lesson binaries" ON)
option(RL_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(RL_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (on in CI presets)" OFF)
option(RL_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
# Linking with lld where the compiler can (scripts/install-deps.sh installs it): GNU ld takes
# about 4 s for each of the larger test and lesson binaries, most of it in their debug
# information, lld about 1.4 s. Only this build's own targets: the installed package does not
# pass it on.
option(RL_USE_LLD "Link with lld when it is available" ON)
if(RL_USE_LLD)
  include(CheckLinkerFlag)
  check_linker_flag(CXX "-fuse-ld=lld" RL_HAVE_LLD)
  if(RL_HAVE_LLD)
    add_link_options(-fuse-ld=lld)
  endif()
endif()
# The workbook (exercises/): "stubs" builds each exercise on the student's file, "solutions" on
# the reference solution instead, "OFF" leaves the workbook out.
set(RL_EXERCISES stubs CACHE STRING "The workbook: stubs, solutions or OFF")
set_property(CACHE RL_EXERCISES PROPERTY STRINGS stubs solutions OFF)
if(NOT RL_EXERCISES MATCHES "^(stubs|solutions|OFF)$")
  message(FATAL_ERROR "RL_EXERCISES = ${RL_EXERCISES}: allowed: stubs, solutions, OFF")
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)  # rl::cli, the lesson command line, is part of the installed toolkit
if(RL_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
endif()
if(RL_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

include(cmake/RLModule.cmake)

# UBSan without its null and alignment checks: they instrument every reference binding and
# member access, which makes each file compile about 1.5 times as long, while ASan itself reports
# a null dereference, and an unaligned access is no error on x86-64. The checks that find bugs in
# numerical code (signed overflow, shifts, bounds, float casts, enum and bool values, division by
# zero, unreachable code, bad downcasts) stay on.
if(RL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=null,alignment
    -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

# Modules. core is the base of all; mdp the base of the algorithms; planning stands alone;
# pomdp builds on mdp, tabular and planning;
# lessons use everything.
add_subdirectory(core)
add_subdirectory(mdp)
add_subdirectory(bandits)
add_subdirectory(tabular)
add_subdirectory(planning)
add_subdirectory(deep)
add_subdirectory(pomdp)
add_subdirectory(lessons)
if(RL_BUILD_TESTS)
  add_subdirectory(tests)
  if(RL_BUILD_LESSONS AND NOT RL_EXERCISES STREQUAL "OFF")
    add_subdirectory(exercises)
  endif()
endif()
if(RL_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

include(cmake/RLInstall.cmake)
