// Explicit instantiation of the analytic derivatives for double (declared extern in
// rnea_derivatives.hpp).

#include "sipline/dynamics/rnea_derivatives.hpp"

namespace sipline {

template struct DerivativeData<double>;

namespace dynamics::detail {
template void derivativesForwardPass<double>(const Model&, DerivativeData<double>&,
                                             const Eigen::Ref<const VectorX<double>>&,
                                             const Eigen::Ref<const VectorX<double>>*,
                                             const Eigen::Ref<const VectorX<double>>*);
template void derivativesBackwardPass<double>(const Model&, DerivativeData<double>&);
}  // namespace dynamics::detail

}  // namespace sipline
