# Benchmarks (Google Benchmark) and figure-producing tools. Never run by ctest; their output is
# quoted in notes and docs/reproduction.md.
find_package(benchmark REQUIRED)
foreach(layer taylor bspline dynamics sip)
  if(TARGET sipline_${layer} AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt")
    add_subdirectory(${layer})
  endif()
endforeach()
