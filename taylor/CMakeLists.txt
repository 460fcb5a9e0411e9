# sipline::taylor — rigorous intervals and univariate Taylor models. Needs Boost (headers) and Eigen.
find_package(Boost 1.70 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

sipline_add_layer(NAME taylor
  SOURCES src/interval.cpp src/taylor_model.cpp
  PUBLIC_DEPS Boost::boost Eigen3::Eigen
  FIND_DEPS "find_dependency(Boost 1.70)" "find_dependency(Eigen3 3.3 NO_MODULE)")
# The rigorous arithmetic assumes no FMA contraction in the code that includes its headers.
target_compile_options(sipline_taylor PUBLIC -ffp-contract=off)
