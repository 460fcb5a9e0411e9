// sipline sip layer: semi-infinite problems — problem files, constraint evaluation (taylor,
// grid, interval), the augmented-Lagrangian solver on Ceres, certification, output files.
#pragma once

#include "sipline/sip/alm.hpp"
#include "sipline/sip/certify.hpp"
#include "sipline/sip/evaluate.hpp"
#include "sipline/sip/expressions.hpp"
#include "sipline/sip/io.hpp"
#include "sipline/sip/plan.hpp"
#include "sipline/sip/problem.hpp"
#include "sipline/sip/problem_spec.hpp"
#include "sipline/sip/residuals.hpp"
