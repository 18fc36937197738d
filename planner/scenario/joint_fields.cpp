// The joint lists of scenario files (initial_joints, q0, joint_line's to, goal_joints).
#include "planner/scenario/field_table_internal.h"


namespace srsplan::scenario::internal {

Eigen::VectorXd Joints(const Ctx& ctx, const YAML::Node& node, const std::string& field, bool check_limits) {
  const Doc& doc = ctx.doc;
  const int n = ctx.model->num_joints();
  YAML::Node values = node;
  std::string values_field = field;
  bool paper = false;
  if (node.IsMap()) {
    internal::CheckMap(doc, node, field, {"values", "convention"});
    values.reset(Child(node, "values"));
    values_field = Join(field, "values");
    if (!values.IsDefined()) doc.Fail(values_field, "missing (expected a list of " + std::to_string(n) + " numbers)");
    if (Has(node, "convention")) {
      paper = internal::Choice(doc, Child(node, "convention"), Join(field, "convention"), {"urdf", "paper"}) == "paper";
    }
  } else if (!node.IsSequence()) {
    doc.Fail(field, "expected a list of " + std::to_string(n) +
                        " numbers or {values: [...], convention: urdf|paper}, got " + internal::Describe(node));
  }
  const auto v = internal::Numbers(doc, values, values_field, static_cast<std::size_t>(n));
  Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(v.data(), n);
  if (paper) {
    if (!ctx.srs) doc.Fail(Join(field, "convention"), "the paper's convention needs an SRS arm: " + ctx.srs_error);
    q = ctx.srs->FromPaper(q);
  }
  if (check_limits) {
    for (int i = 0; i < n; ++i) {
      const Joint& j = ctx.model->joint(i);
      if (q[i] < j.lower_rad || q[i] > j.upper_rad) {
        doc.Fail(Index(values_field, static_cast<std::size_t>(i)),
                 "expected a value inside the limits of joint " + std::to_string(i + 1) + " '" + j.name + "' [" +
                     Fmt(j.lower_rad) + ", " + Fmt(j.upper_rad) + "] rad, got " + Fmt(v[static_cast<std::size_t>(i)]) +
                     (paper ? " (" + Fmt(q[i]) + " in the URDF convention)" : ""));
      }
    }
  }
  return q;
}

}  // namespace srsplan::scenario::internal
