// sipline sip layer: semi-infinite problems — problem files, options, constraint evaluation
// (taylor, grid, interval), planning (augmented Lagrangian on Ceres), certification, output
// files. The optimiser's machinery (residual blocks, row expressions, workspaces) is private.
#pragma once

#include "sipline/sip/certify.hpp"
#include "sipline/sip/evaluate.hpp"
#include "sipline/sip/io.hpp"
#include "sipline/sip/motion.hpp"
#include "sipline/sip/options.hpp"
#include "sipline/sip/plan.hpp"
#include "sipline/sip/problem.hpp"
#include "sipline/sip/problem_spec.hpp"
#include "sipline/sip/solver.hpp"
