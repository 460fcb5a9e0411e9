// The row expressions in double (instants: grid method, samples, witnesses) and in Interval
// arithmetic (the interval method), instantiated once.
#include "rows/expressions.hxx"
#include "sipline/taylor.hpp"

namespace sipline::sip::detail {

template void computeExpressions<double>(const Problem&, const VectorX<double>&,
                                         const VectorX<double>&, const VectorX<double>&,
                                         const VectorX<double>&, const ContactInputs<double>&,
                                         Workspace<double>&, Expressions<double>*);
template void computeExpressions<Interval>(const Problem&, const VectorX<Interval>&,
                                           const VectorX<Interval>&, const VectorX<Interval>&,
                                           const VectorX<Interval>&, const ContactInputs<Interval>&,
                                           Workspace<Interval>&, Expressions<Interval>*);
template void freeBaseDynamics<double>(const Problem&, const VectorX<double>&,
                                       const VectorX<double>&, const VectorX<double>&,
                                       const VectorX<double>&, const ContactInputs<double>&,
                                       Workspace<double>&, VectorX<double>&, VectorX<double>&,
                                       VectorX<double>&, ContactInputs<double>&);

}  // namespace sipline::sip::detail
