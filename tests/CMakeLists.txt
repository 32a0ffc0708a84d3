find_package(Catch2 2 REQUIRED)

# Build time (README "Build time"): the tests' own code compiles at -O1, a third of the compile
# time of the Release -O3, while the product they test (rotkit_core, rotkit_io and rotkit_cli,
# linked in) keeps the build type's flags. In the sanitizer build the tests' own code is compiled
# at -O0 (a third of the compile time of -O1 under -fsanitize; it does little of the work at run
# time, still instrumented), and the product at the sanitizer build's -O1. Fuzz builds keep -O1.
if(ROTKIT_FUZZ)
elseif(ROTKIT_SANITIZE)
  set(ROTKIT_TEST_OPTIONS -O0)
else()
  set(ROTKIT_TEST_OPTIONS $<$<CONFIG:Release,RelWithDebInfo,MinSizeRel>:-O1>)
endif()

add_library(rotkit_catch_main STATIC catch_main.cpp)
target_link_libraries(rotkit_catch_main PUBLIC Catch2::Catch2)
target_compile_options(rotkit_catch_main PRIVATE ${ROTKIT_TEST_OPTIONS})
target_compile_definitions(rotkit_catch_main PUBLIC
  ROTKIT_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  ROTKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(ROTKIT_SANITIZE)
  # support/test_size.hpp: the large inputs a fifth as long under the sanitizers.
  target_compile_definitions(rotkit_catch_main PUBLIC ROTKIT_SANITIZED=1)
endif()
if(ROTKIT_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 with -fsanitize=address warns "may be used uninitialized" inside libstdc++'s <regex>,
  # which Catch2's main instantiates: a known false positive of the instrumented code (GCC's
  # manual: -fsanitize=address may cause false warnings). Only this file, only this build.
  target_compile_options(rotkit_catch_main PRIVATE -Wno-maybe-uninitialized)
endif()

include(Catch)

# What the test executables share (tests/support): `rotkit ARGS` run in-process through the real
# main path, the reference vectors, portable random fixtures and test byte sources.
file(GLOB support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(rotkit_test_support STATIC ${support_sources})
target_link_libraries(rotkit_test_support PUBLIC rotkit_cli)
target_include_directories(rotkit_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(rotkit_test_support PRIVATE ROTKIT_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_options(rotkit_test_support PRIVATE ${ROTKIT_TEST_OPTIONS})

# One test executable per layer, mirroring src/: every .cpp in tests/<layer>/ goes into it.
foreach(layer core io cli)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp)
  if(sources)
    add_executable(${layer}_tests ${sources})
    target_link_libraries(${layer}_tests PRIVATE rotkit_catch_main rotkit_${layer} rotkit_test_support)
    target_compile_options(${layer}_tests PRIVATE ${ROTKIT_TEST_OPTIONS})
    catch_discover_tests(${layer}_tests TEST_PREFIX "${layer}: ")
    # Unity sources of up to 8 test files (as src/, README "Build time"): Catch2's macros make
    # unique names; a helper in a test file's anonymous namespace needs a name of its own in its
    # executable, and the constants the files share come from support/constants.hpp.
    if(ROTKIT_UNITY_BUILD)
      set_target_properties(${layer}_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
    endif()
  endif()
endforeach()
# The third-party headers are parsed once, into cli_tests' precompiled header, which io_tests
# reuses. GCC uses a PCH only where every -D given to make it is given the same: io_tests has
# cli_tests' macros (FMT_SHARED, ROTKIT_TEST_DIR, ROTKIT_SOURCE_DIR), core_tests (no fmt) and the
# fuzz replays (no Catch2 main) do not, and compile without one.
target_precompile_headers(cli_tests PRIVATE <catch2/catch.hpp> <Eigen/Core> <Eigen/Geometry>
  <fmt/format.h> <nlohmann/json.hpp> <CLI/CLI.hpp>)
target_precompile_headers(io_tests REUSE_FROM cli_tests)

# Golden black-box cases: each folder under tests/golden/ holds cmd (arguments, run in that
# folder), and the expected stdout (expout), stderr (experr) and exit status (expstatus).
file(GLOB golden_cases LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/golden/*/*)
foreach(case ${golden_cases})
  if(IS_DIRECTORY ${case} AND EXISTS ${case}/cmd)
    file(RELATIVE_PATH name ${CMAKE_CURRENT_SOURCE_DIR}/golden ${case})
    add_test(NAME "golden: ${name}"
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_golden.sh $<TARGET_FILE:rotkit> ${case})
  endif()
endforeach()

add_subdirectory(fuzz)

# README "Beyond one machine": the GNU parallel recipes give one process's output byte for byte
# (skipped when parallel is not installed).
# The sanitizer build runs them on 40k rows (the issue's 200k in the Release build).
if(ROTKIT_SANITIZE)
  set(recipe_rows 40000)
else()
  set(recipe_rows 200000)
endif()
add_test(NAME "parallel: GNU parallel recipes give one process's output byte for byte"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/parallel_recipes.sh $<TARGET_FILE:rotkit> ${recipe_rows})
set_tests_properties("parallel: GNU parallel recipes give one process's output byte for byte"
  PROPERTIES SKIP_RETURN_CODE 77)

add_test(NAME "layering: core and io do not include upper layers"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.sh ${PROJECT_SOURCE_DIR}/src)

# Completions, man page, install and package (tests/dist).
add_subdirectory(dist)
