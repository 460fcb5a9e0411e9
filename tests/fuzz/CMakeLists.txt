# Fuzzed loaders: the problem reader, the URDF loader and the solution reader.
#
# Each harness (<name>_fuzz.cpp) defines LLVMFuzzerTestOneInput. Always built: fuzz_replay_<name>,
# the harness with a plain main() (replay_main.cpp) that ctest runs over the seed corpus (the
# repo's own problem files, URDFs and solutions) and over every crash input ever found
# (regressions/<name>/), in the normal and the sanitizer builds, with any compiler. Inputs under
# pending/<name>/ are findings not fixed yet: not replayed.
# With -DSIPLINE_FUZZ=ON and clang (scripts/fuzz.sh): fuzz_<name>, the libFuzzer binaries.
if(NOT TARGET sipline_sip)
  return()
endif()

set(_root ${PROJECT_SOURCE_DIR})
file(GLOB _problem_seeds ${_root}/examples/*.yaml ${_root}/tests/*/data/*.yaml)
file(GLOB _urdf_seeds ${_root}/models/*.urdf ${_root}/tests/*/data/*.urdf)
set(_solution_seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus/solution)
set(_problem_libs sipline::sip)
set(_urdf_libs sipline::dynamics)
set(_solution_libs sipline::sip)

foreach(name problem urdf solution)
  add_executable(fuzz_replay_${name} ${name}_fuzz.cpp replay_main.cpp)
  target_compile_options(fuzz_replay_${name} PRIVATE ${SIPLINE_WARNINGS})
  target_link_libraries(fuzz_replay_${name} PRIVATE ${_${name}_libs})
  add_test(NAME fuzz.${name}.replay
    COMMAND fuzz_replay_${name} ${_${name}_seeds} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  set_tests_properties(fuzz.${name}.replay PROPERTIES LABELS fuzz TIMEOUT 300)
  if(SIPLINE_FUZZ)
    add_executable(fuzz_${name} ${name}_fuzz.cpp)
    target_link_libraries(fuzz_${name} PRIVATE ${_${name}_libs})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
