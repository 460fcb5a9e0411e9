# Benchmarks (Google Benchmark) and figure-producing tools. Never run by ctest (but for the peer
# baseline's derivative check, label peers); their output is quoted in notes and
# docs/reproduction.md.
find_package(benchmark REQUIRED)
foreach(layer taylor bspline dynamics sip)
  if(TARGET sipline_${layer} AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt")
    add_subdirectory(${layer})
  endif()
endforeach()
# Optional peer baselines (IPOPT): skipped with a message when their solver is not installed.
if(TARGET sipline_sip)
  add_subdirectory(peers)
endif()
