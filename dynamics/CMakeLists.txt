# sipline::dynamics — rigid-body tree from URDF (re-rootable) and Scalar-generic algorithms.
# Depends on Eigen and urdfdom only: never on the taylor, bspline or Ceres headers.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)

sipline_add_layer(NAME dynamics
  SOURCES src/model.cpp src/urdf.cpp src/instantiate.cpp src/instantiate_derivatives.cpp
    src/ancestor_pairs.cpp
    src/collision.cpp src/appearance.cpp
  PUBLIC_DEPS Eigen3::Eigen urdfdom::urdfdom_model
  FIND_DEPS "find_dependency(Eigen3 3.3 NO_MODULE)" "find_dependency(urdfdom)")
