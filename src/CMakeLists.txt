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

add_executable(rotkit cli/main.cpp)
target_link_libraries(rotkit PRIVATE rotkit_cli)
