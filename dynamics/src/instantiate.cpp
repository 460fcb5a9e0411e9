// Explicit instantiation of the algorithms for double (declared extern in the headers), so that
// users of the double algorithms do not compile them again.

#include "sipline/dynamics.hpp"

namespace sipline {

template struct Data<double>;

namespace dynamics::detail {
template void rneaImpl<double>(const Model&, Data<double>&,
                               const Eigen::Ref<const VectorX<double>>&,
                               const Eigen::Ref<const VectorX<double>>&,
                               const Eigen::Ref<const VectorX<double>>&,
                               std::span<const ExternalWrench<double>>);
template void forwardKinematicsImpl<double>(const Model&, Data<double>&,
                                            const Eigen::Ref<const VectorX<double>>&,
                                            const Eigen::Ref<const VectorX<double>>*,
                                            const Eigen::Ref<const VectorX<double>>*, bool);
}  // namespace dynamics::detail

}  // namespace sipline
