// sipline::dynamics — rigid-body tree from URDF, re-rootable at any link, with Scalar-generic
// algorithms (double, ceres::Jet, sipline::Interval, sipline::TaylorModel<N>, sipline::Dual):
// forward kinematics, inverse dynamics with the ground wrench on the root, centre of mass,
// centroidal momentum, ZMP and division-free contact constraints, torque time derivatives.
#pragma once

#include "sipline/dynamics/centroidal.hpp"
#include "sipline/dynamics/contact.hpp"
#include "sipline/dynamics/data.hpp"
#include "sipline/dynamics/dual.hpp"
#include "sipline/dynamics/kinematics.hpp"
#include "sipline/dynamics/model.hpp"
#include "sipline/dynamics/rnea.hpp"
#include "sipline/dynamics/spatial.hpp"
