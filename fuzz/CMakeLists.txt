# Fuzz targets. With RADIANT_FUZZ=ON (clang; the `fuzz` preset, tools/fuzz.sh) each target is
# also built for libFuzzer as fuzz_NAME (all of them: the target fuzz_targets). Every build has
# replay_NAME, a plain program that runs a target on files; the tests replay every input in
# fuzz/regressions/NAME with it.
option(RADIANT_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
get_property(plugins GLOBAL PROPERTY RADIANT_PLUGINS)
set(fuzz_targets scene_xml mesh serialized image volume)
if(RADIANT_FUZZ)
  # With the program, so that the tests can run the bad inputs on its sanitized build too.
  add_custom_target(fuzz_targets)
  add_dependencies(fuzz_targets radiant)
endif()
foreach(target ${fuzz_targets})
  set(sources ${target}.cpp fuzz_target.cpp)
  if(RADIANT_FUZZ)
    add_executable(fuzz_${target} ${sources})
    target_link_libraries(fuzz_${target} PRIVATE radiant::core)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzz_${target} ${plugins})
    add_dependencies(fuzz_targets fuzz_${target})
  endif()
  add_executable(replay_${target} ${sources} replay_main.cpp)
  target_link_libraries(replay_${target} PRIVATE radiant::core)
  add_dependencies(replay_${target} ${plugins})
  if(RADIANT_TESTS)
    file(GLOB inputs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target}/*)
    add_test(NAME fuzz.replay_${target} COMMAND replay_${target} ${inputs})
  endif()
endforeach()

# The clang build in every test run (CI's included): with clang++ installed, fuzz.clang_build
# builds the core, every plugin and the libFuzzer targets with clang, ASan and UBSan and the
# project's warnings as errors (the `fuzz` preset) and the program in RADIANT_FUZZ_BUILD_DIR;
# fuzz.clang_syntax compiles the tests and benchmarks with clang -Werror (syntax only); then fuzz.sanitized_bad_inputs runs the
# bad inputs on that program, fuzz.sanitized_hard_cases renders the hard cases with it (path and
# volpath), and for each target fuzz.sanitized_replay_NAME replays
# fuzz/regressions/NAME under the sanitizers and fuzz.smoke_NAME fuzzes it for
# RADIANT_FUZZ_SMOKE_SECONDS. A finding fails the test, and its log names the saved input.
find_program(RADIANT_CLANGXX clang++)
if(RADIANT_TESTS AND NOT RADIANT_FUZZ AND RADIANT_CLANGXX)
  set(RADIANT_FUZZ_SMOKE_SECONDS 30 CACHE STRING "Seconds each fuzz target runs in the tests")
  set(RADIANT_FUZZ_BUILD_DIR ${CMAKE_BINARY_DIR}/fuzz-clang CACHE PATH
    "Where the tests build the sanitized fuzz targets (build-fuzz reuses tools/fuzz.sh's build)")
  set(fuzz_sh bash ${PROJECT_SOURCE_DIR}/tools/fuzz.sh --dir ${RADIANT_FUZZ_BUILD_DIR})
  add_test(NAME fuzz.clang_build COMMAND ${fuzz_sh} --build-only)
  set_tests_properties(fuzz.clang_build PROPERTIES FIXTURES_SETUP fuzz_clang TIMEOUT 3000)
  add_test(NAME fuzz.clang_syntax
    COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/clang_syntax.py ${CMAKE_BINARY_DIR})
  set_tests_properties(fuzz.clang_syntax PROPERTIES TIMEOUT 900)
  # Some cases load this build's test plugins (tests/plugins/bad, abi) into the clang program.
  # In a build that is itself sanitized (the `sanitize` preset) those carry GCC's ASan runtime,
  # which clang's refuses to share a process with; there test_bad_inputs' own Cases/* run the
  # cases on that build's sanitized program instead.
  if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
    add_test(NAME fuzz.sanitized_bad_inputs COMMAND test_bad_inputs --gtest_filter=Cases/*)
    set_tests_properties(fuzz.sanitized_bad_inputs PROPERTIES FIXTURES_REQUIRED fuzz_clang
      TIMEOUT 900 ENVIRONMENT
      "RADIANT_TEST_BINARY=${RADIANT_FUZZ_BUILD_DIR}/bin/radiant;ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:fast_unwind_on_malloc=0;LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tools/lsan.supp:print_suppressions=0;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
  endif()
  add_test(NAME fuzz.sanitized_hard_cases COMMAND ${fuzz_sh} --no-build --hard path volpath)
  set_tests_properties(fuzz.sanitized_hard_cases PROPERTIES FIXTURES_REQUIRED fuzz_clang
    TIMEOUT 900)
  foreach(target ${fuzz_targets})
    add_test(NAME fuzz.sanitized_replay_${target} COMMAND ${fuzz_sh} --no-build --replay ${target})
    add_test(NAME fuzz.smoke_${target}
      COMMAND ${fuzz_sh} --no-build --smoke ${RADIANT_FUZZ_SMOKE_SECONDS} ${target})
    set_tests_properties(fuzz.sanitized_replay_${target} fuzz.smoke_${target} PROPERTIES
      FIXTURES_REQUIRED fuzz_clang TIMEOUT 600)
  endforeach()
endif()
