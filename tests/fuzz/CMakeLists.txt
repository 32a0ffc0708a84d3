# Fuzz harnesses (see README "Sanitizers and fuzzing"). With ROTKIT_FUZZ=ON (clang) each harness
# is a libFuzzer binary; ctest runs each for a few seconds on its committed corpus. Otherwise
# (gcc) each harness is linked with replay_main.cpp and ctest replays the committed corpus
# through it, so the harnesses keep building and the corpus keeps passing without clang.
if(NOT ROTKIT_FUZZ)
  # The replay driver, compiled once for the five harnesses.
  add_library(fuzz_replay_main OBJECT replay_main.cpp)
  target_compile_options(fuzz_replay_main PRIVATE ${ROTKIT_TEST_OPTIONS})
endif()
set(ROTKIT_FUZZ_TARGETS fuzz_records fuzz_json fuzz_representation fuzz_literal fuzz_roundtrip)
foreach(target ${ROTKIT_FUZZ_TARGETS})
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  if(ROTKIT_FUZZ)
    add_executable(${target} ${target}.cpp)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${target} PRIVATE rotkit_cli)
    # New inputs go to a folder in the build tree, never into the committed corpus.
    set(found ${CMAKE_CURRENT_BINARY_DIR}/found/${target})
    file(MAKE_DIRECTORY ${found})
    add_test(NAME "fuzz: ${target} (5 s)"
      COMMAND ${target} -max_total_time=5 -timeout=10 -rss_limit_mb=2048 ${found} ${corpus})
  else()
    add_executable(${target}_replay ${target}.cpp)
    target_link_libraries(${target}_replay PRIVATE fuzz_replay_main rotkit_cli)
    target_compile_options(${target}_replay PRIVATE ${ROTKIT_TEST_OPTIONS})
    add_test(NAME "fuzz: ${target} corpus replay" COMMAND ${target}_replay ${corpus})
  endif()
endforeach()
