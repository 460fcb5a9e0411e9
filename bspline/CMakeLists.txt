# sipline::bspline — B-spline joint trajectories, convex-hull limits, Bernstein range bounds.
# Needs sipline::taylor and Eigen.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

sipline_add_layer(NAME bspline
  SOURCES src/bspline.cpp src/parameterization.cpp src/limits.cpp src/bernstein.cpp src/check.cpp
  PUBLIC_DEPS sipline::taylor Eigen3::Eigen
  COMPONENT_DEPS taylor
  FIND_DEPS "find_dependency(Eigen3 3.3 NO_MODULE)")
