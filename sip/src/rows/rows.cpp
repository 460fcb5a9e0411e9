// Row facts that need the problem (rows.hpp).
#include "rows/rows.hpp"

namespace sipline::sip::detail {

std::string rowUnit(const Problem& problem, const Row& row) {
  const RowTraits& t = rowTraits(row.type);
  if (t.family == RowFamily::joint_torque) {
    const Model& model = problem.model();
    const Joint& j = row.type == RowType::mimic_torque
                         ? model.treeJoints()[static_cast<std::size_t>(row.joint)]
                         : model.joints()[static_cast<std::size_t>(row.joint)];
    if (j.type == JointType::prismatic) return row.type == RowType::torque_change ? "N/s" : "N";
  }
  if (t.family == RowFamily::clearance) {
    const ClearanceKind k = problem.clearanceTerms()[static_cast<std::size_t>(row.clearance)].kind;
    return k == ClearanceKind::plane || k == ClearanceKind::box ? "m" : "m^2";
  }
  return std::string(t.unit);
}

}  // namespace sipline::sip::detail
