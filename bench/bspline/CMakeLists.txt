sipline_add_bench(NAME bspline_bench SOURCES bernstein_bench.cpp span_models_bench.cpp
  LIBS sipline::bspline)
target_link_libraries(bspline_bench PRIVATE benchmark::benchmark_main)
find_library(MPFR_LIBRARY mpfr REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
add_executable(bspline_tightness tightness.cpp)
target_compile_options(bspline_tightness PRIVATE ${SIPLINE_WARNINGS})
target_link_libraries(bspline_tightness PRIVATE sipline::bspline ${MPFR_LIBRARY} ${GMP_LIBRARY})
