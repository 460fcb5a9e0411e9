// The row expressions on the optimiser's Jet (the heaviest instantiation: the dynamics on
// Dual<Jet<double, 32>>), once.
#include "rows/expressions.hxx"
#include "rows/jet.hpp"

namespace sipline::sip::detail {

template void computeExpressions<Jet>(const Problem&, const VectorX<Jet>&, const VectorX<Jet>&,
                                      const VectorX<Jet>&, const VectorX<Jet>&,
                                      const ContactInputs<Jet>&, Workspace<Jet>&,
                                      Expressions<Jet>*);

}  // namespace sipline::sip::detail
