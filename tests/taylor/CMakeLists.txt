find_library(MPFR_LIBRARY mpfr REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
# containment_test.cpp is the only file that instantiates every order 1..12; the others use a
# few orders. mpfr_reference.hpp holds the MPFR reference arithmetic they share.
sipline_add_test(NAME taylor_test
  SOURCES containment_test.cpp interval_test.cpp taylor_model_test.cpp eigen_test.cpp
          elementary_test.cpp building_blocks_test.cpp taylor_model_n_test.cpp
  LIBS sipline::taylor GTest::gmock ${MPFR_LIBRARY} ${GMP_LIBRARY}
  LABELS taylor)
