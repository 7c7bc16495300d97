# helix: way-point paths smoothed with motion primitives (Bottasso, Leonello & Savini, 2007).
cmake_minimum_required(VERSION 3.25)
project(helix VERSION 0.1.0 DESCRIPTION "Trajectory smoothing with motion primitives" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# RelWithDebInfo keeps line tables (-g1: backtraces, perf and sanitizer reports keep file:line)
# rather than full -g, which costs 35-120 % more compile time on the Jet-heavy files (measured on
# linearize.cpp 23 s -> 51 s); -DHELIX_FULL_DEBUG_INFO=ON for variables and types in a debugger.
option(HELIX_FULL_DEBUG_INFO "Full -g in RelWithDebInfo instead of line tables (-g1)" OFF)
if(NOT HELIX_FULL_DEBUG_INFO)
  add_compile_options($<$<CONFIG:RelWithDebInfo>:-g1>)
endif()

# Unity builds (CMake batches of 8 sources per target compiled as one): every batch parses the
# Eigen, Ceres, Fast DDS and CLI11 headers and instantiates their templates once instead of eight
# times (the CLI's 14 batched files: 134 s of compiling -> 27 s; the sanitized tree 10.6 -> 6 min).
# -DCMAKE_UNITY_BUILD=OFF compiles file by file; clang_tidy checks the batches too
# (deploy/check-tidy.sh).
if(NOT DEFINED CMAKE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON CACHE BOOL "Compile the sources of a target in batches (unity build)")
endif()

set(HELIX_SANITIZE "" CACHE STRING "Comma-separated sanitizers for every target, e.g. address,undefined")
if(HELIX_SANITIZE)
  add_compile_options(-fsanitize=${HELIX_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${HELIX_SANITIZE})
endif()

# libFuzzer harnesses (tests/fuzz) beside the tests, in the sanitized tree (clang only): every
# target instrumented for coverage, so one build serves the sanitizer pass and the fuzz pass.
option(HELIX_FUZZ "Also build the libFuzzer harnesses of tests/fuzz (clang, HELIX_SANITIZE with address)" OFF)
if(HELIX_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HELIX_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  if(NOT HELIX_SANITIZE MATCHES "address")
    message(FATAL_ERROR "HELIX_FUZZ needs the address sanitizer: -DHELIX_SANITIZE=address,undefined")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link
                      -fsanitize-coverage-ignorelist=${PROJECT_SOURCE_DIR}/tests/fuzz/coverage_ignorelist.txt)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode nvecserial sunlinsoldense sunmatrixdense)
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
# IPOPT (Debian coinor-libipopt-dev) for the maneuver solver's optimality cross-check only
# (libcore/crosscheck, `helix library crosscheck`); without it the suite passes and the command
# says it is missing.
find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(IPOPT IMPORTED_TARGET ipopt)
endif()
option(HELIX_WITH_IPOPT "Build the IPOPT cross-check of the maneuver solver" ${IPOPT_FOUND})
if(HELIX_WITH_IPOPT AND NOT IPOPT_FOUND)
  message(FATAL_ERROR "HELIX_WITH_IPOPT needs IPOPT: apt-get install coinor-libipopt-dev")
endif()

# Warnings as errors on project code only (generated IDL code is not ours).
add_library(helix_warnings INTERFACE)
target_compile_options(helix_warnings INTERFACE -Wall -Wextra -Werror)

include(GNUInstallDirs)
include(CTest)

add_subdirectory(idl)
add_subdirectory(libcore)
add_subdirectory(services)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

# What a host's services read besides their binaries (docs/deploy.md): the QoS profiles, the
# vehicle data, the sim and estimator configurations, the deployment files and systemd units.
install(FILES deploy/qos/helix-qos.xml libcore/vehicle/data/lynx.yaml libcore/vehicle/data/uh60a.yaml
  DESTINATION ${CMAKE_INSTALL_DATADIR}/helix)
install(DIRECTORY deploy/sim deploy/estimator deploy/missions deploy/hosts deploy/systemd
  DESTINATION ${CMAKE_INSTALL_DATADIR}/helix)
