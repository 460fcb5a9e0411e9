// README.md, "The library in a few lines": the code between the markers is copied verbatim into
// the README (tests/docs/check_snippets.py keeps the two identical). A program of its own, run
// from the repository's root (label e2e: it plans the whole kick, Release only).
// [example-begin readme]
#include <iostream>
#include <sipline/sip.hpp>
using namespace sipline;

int main() {
  auto t = TaylorModel<10>::identity(Interval(0.0, 0.1));  // rigorous model of t on [0, 0.1]
  auto f = sin(3.0 * t) * exp(t);                          // every rounding in the remainder
  Interval range = bernsteinBound(f, 2);                   // proven range of f on [0, 0.1]

  Model robot =
      Model::fromUrdf("models/hrp2_like.urdf", "r_sole");  // re-rooted at the support foot
  Data<TaylorModel<10>> data(robot);                       // dynamics on any Scalar

  auto problem = sip::Problem::load("examples/kick.yaml");  // YAML problem, checked keys
  auto result = sip::plan(problem, problem.spec().plan);
  bool safe = result.certificate.allProven();  // every constraint, every instant
  std::cout << "sin(3t) exp(t) on [0, 0.1] lies in " << range << "; the kick is certified: " << safe
            << "\n";
  return safe ? 0 : 1;
}
// [example-end]
