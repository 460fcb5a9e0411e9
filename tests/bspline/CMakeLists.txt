find_library(MPFR_LIBRARY mpfr REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
sipline_add_test(NAME bspline_test
  SOURCES bspline_test.cpp span_models_test.cpp parameterization_test.cpp limits_test.cpp
          bernstein_test.cpp bernstein_n_test.cpp
  LIBS sipline::bspline ${MPFR_LIBRARY} ${GMP_LIBRARY}
  LABELS bspline)
