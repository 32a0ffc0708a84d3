cmake_minimum_required(VERSION 3.25)
project(rotkit VERSION 0.1.0 DESCRIPTION "3D rotations from the command line" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ROTKIT_BUILD_TESTS "Build the test suite" ON)
option(ROTKIT_WERROR "Treat warnings as errors" OFF)
option(ROTKIT_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(ROTKIT_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; implies the sanitizers)" OFF)
option(ROTKIT_UNITY_BUILD "Compile src/core and src/cli as unity sources of up to 16 files (src/CMakeLists.txt)" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

add_compile_options(-Wall -Wextra)
# Every result rounds as the source is written, on every CPU: GCC's default for C++ is
# -ffp-contract=fast, which fuses a * b + c into one fma wherever the target has one (arm64,
# ppc64el, s390x; x86-64 with -march=native), and changes the last bit of results between
# machines. On the x86-64 baseline there is no fma to fuse into: the code is the same.
add_compile_options(-ffp-contract=off)
if(ROTKIT_WERROR)
  add_compile_options(-Werror)
endif()
if(ROTKIT_SANITIZE)
  # -O1 -g1 after the build type's flags: half the compile time of -O2 -g (Eigen and Catch2), line
  # numbers in the reports. With the Debug build type, asserts (Eigen's index checks) stay on.
  add_compile_options(-O1 -g1 -fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

if(ROTKIT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ROTKIT_FUZZ needs clang (CC=clang-14 CXX=clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(src)
add_subdirectory(completions)
add_subdirectory(man)
add_subdirectory(bench)

if(ROTKIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(GNUInstallDirs)
install(TARGETS rotkit RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
include(cmake/Packaging.cmake)
