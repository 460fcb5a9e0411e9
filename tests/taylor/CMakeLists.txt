find_library(MPFR_LIBRARY mpfr REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
sipline_add_test(NAME taylor_test
  SOURCES interval_test.cpp taylor_model_test.cpp
  LIBS sipline::taylor ${MPFR_LIBRARY} ${GMP_LIBRARY}
  LABELS taylor)
