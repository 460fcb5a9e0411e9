# sipline::taylor — rigorous intervals and univariate Taylor models. Needs Boost (headers), Eigen
# and GNU MPFR (the rigorous elementary-function backend, found with pkg-config).
find_package(Boost 1.70 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr)

sipline_add_layer(NAME taylor
  SOURCES src/interval.cpp src/elementary_mpfr.cpp src/taylor_model.cpp
  PUBLIC_DEPS Boost::boost Eigen3::Eigen
  FIND_DEPS "find_dependency(Boost 1.70)" "find_dependency(Eigen3 3.3 NO_MODULE)"
            "find_dependency(PkgConfig)" "pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr)")
# MPFR is used by the sources only (no public header includes mpfr.h); a static library's consumer
# still links it, hence the find_dependency lines above.
target_link_libraries(sipline_taylor PRIVATE PkgConfig::MPFR)
# The rigorous arithmetic assumes no FMA contraction in the code that includes its headers.
target_compile_options(sipline_taylor PUBLIC -ffp-contract=off)
