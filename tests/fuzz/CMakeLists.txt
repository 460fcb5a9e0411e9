# Fuzzed loaders: the problem reader (and the problem it builds), the URDF loader, the solution
# reader and what `sipline view` reads (view: solution, certificate, simulation).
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
set(_problem_seeds ${_problem_seeds} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/problem)
find_package(nlohmann_json 3 REQUIRED)
# view: the tool's reader itself (sip/tools/view_command.cpp), with the simulation's when built.
set(_view_seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus/view)
set(_view_libs sipline::sip nlohmann_json::nlohmann_json)
set(_view_sources ${PROJECT_SOURCE_DIR}/sip/tools/view_command.cpp
                  ${PROJECT_SOURCE_DIR}/sip/tools/data_dir.cpp)
if(TARGET sipline_simulate)
  list(APPEND _view_libs sipline::simulate)
endif()

foreach(name problem urdf solution view)
  foreach(target fuzz_replay_${name} fuzz_${name})
    if(target STREQUAL "fuzz_${name}" AND NOT SIPLINE_FUZZ)
      continue()
    endif()
    if(target STREQUAL "fuzz_${name}")
      add_executable(${target} ${name}_fuzz.cpp ${_${name}_sources})
      target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    else()
      add_executable(${target} ${name}_fuzz.cpp replay_main.cpp ${_${name}_sources})
      target_compile_options(${target} PRIVATE ${SIPLINE_WARNINGS})
    endif()
    target_link_libraries(${target} PRIVATE ${_${name}_libs})
    target_compile_definitions(${target} PRIVATE SIPLINE_FUZZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/sip/tools
                                                 ${PROJECT_SOURCE_DIR}/sip/src)
    if(name STREQUAL "view" AND TARGET sipline_simulate)
      target_compile_definitions(${target} PRIVATE SIPLINE_HAVE_SIMULATE=1)
    endif()
  endforeach()
  add_test(NAME fuzz.${name}.replay
    COMMAND fuzz_replay_${name} ${_${name}_seeds} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  set_tests_properties(fuzz.${name}.replay PROPERTIES LABELS fuzz TIMEOUT 300)
endforeach()
