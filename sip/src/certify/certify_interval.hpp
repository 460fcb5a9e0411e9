// Rigorous certification of the continuous rows on one evaluation interval (private to sip):
// rigorous Taylor models of order N on the interval's time box, bisected where undecided.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "sipline/bspline.hpp"
#include "sipline/sip/certify.hpp"
#include "sipline/sip/problem.hpp"

namespace sipline::sip::detail {

// The verdict of one row on one interval (hull of its boxes).
struct BoxResult {
  Interval enclosure;
  double margin;
  Status status;
  double witness_time = 0.0, witness_value = 0.0;
  int depth = 0;
  std::string note;  // why the interval could not be evaluated (empty: it could)
};

// Records the bound b of `row` on one box at bisection depth `depth` into res (the enclosure the
// hull over the boxes, the deepest depth); true, and the margin updated, when b lies within the
// row's bounds.
inline bool recordBound(BoxResult& res, const Interval& b, const Row& row, int depth) {
  res.enclosure = res.depth < 0 ? b : hull(res.enclosure, b);
  if (res.depth < 0) res.depth = 0;
  res.depth = std::max(res.depth, depth);
  if (b.lower() >= row.lo && b.upper() <= row.hi) {
    res.margin = std::min(res.margin, std::min(row.hi - b.upper(), b.lower() - row.lo));
    return true;
  }
  return false;
}

// Certifies every row active on evaluation interval `interval` (Problem::rowActive; see
// certify.hpp for the rules); fills results[row] (initialised by the caller: enclosure 0,
// margin +inf, proven, depth -1). `contact_spline`: Problem::contactSpline (null without extra
// contacts).
template <int N>
void certifyInterval(const Problem& p, const BSpline& spline, const BSpline* contact_spline,
                     double duration, int interval, int max_depth, std::vector<BoxResult>* results);

}  // namespace sipline::sip::detail
