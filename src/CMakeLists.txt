# Layering: core is pure math on Eigen; io reads and writes streams; cli wires CLI11.
# core is compiled with no include path into src/, so `#include "io/..."` or "cli/..." from
# core cannot compile; tests/layering checks io does not include cli.

file(GLOB ROTKIT_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_library(rotkit_core STATIC ${ROTKIT_CORE_SOURCES})
target_link_libraries(rotkit_core PUBLIC Eigen3::Eigen)
target_include_directories(rotkit_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

file(GLOB ROTKIT_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp)
add_library(rotkit_io STATIC ${ROTKIT_IO_SOURCES})
target_link_libraries(rotkit_io PUBLIC rotkit_core fmt::fmt nlohmann_json::nlohmann_json)

file(GLOB ROTKIT_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
list(REMOVE_ITEM ROTKIT_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp)
add_library(rotkit_cli STATIC ${ROTKIT_CLI_SOURCES})
target_link_libraries(rotkit_cli PUBLIC rotkit_io CLI11::CLI11)
# Private: only app.cpp reads it, and a macro of ours on the tests' command line would keep them
# from sharing one precompiled header (tests/CMakeLists.txt).
target_compile_definitions(rotkit_cli PRIVATE ROTKIT_VERSION="${PROJECT_VERSION}")

# Build time (README "Build time"): core and cli compile as unity sources of up to 16 of their
# .cpp files (CMake's UNITY_BUILD), so the third-party headers (CLI11, Eigen, fmt) are parsed,
# and the inline functions and templates of theirs that the files use compiled, once per 16
# files instead of once per file: rotkit from scratch in Release on 2 cores in about a third of
# the time. A name in a .cpp's anonymous namespace must therefore be unique in its library.
# The row path that every row of a stream goes through (io, and cli's row source, sink,
# pipeline, read-ahead and threads; none of them includes CLI11) compiles file by file: in a
# unity source GCC optimised it otherwise and JSON Lines conversion ran about 7% slower.
# -DROTKIT_UNITY_BUILD=OFF compiles every file by itself.
if(ROTKIT_UNITY_BUILD)
  set_target_properties(rotkit_core rotkit_cli PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 16)
  set_source_files_properties(cli/row_source.cpp cli/row_sink.cpp cli/row_pipeline.cpp
    cli/row_prefetch.cpp cli/parallel.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endif()

add_executable(rotkit cli/main.cpp)
target_link_libraries(rotkit PRIVATE rotkit_cli)
