// The `solvers` section: KDL's, TRAC-IK's and the SRS IK's options, read into the registry's SolverConfig.
#include "planner/scenario/field_table_internal.h"

#include <algorithm>
#include <set>

namespace srsplan::scenario::internal {

// A solver entry being read: the config and the name the entry asked for.
struct SolverBuild {
  SolverConfig config;
  bool q0_auto{false};
  std::string requested;
  std::optional<bool> exact, fallback;  // SRS flags given explicitly
  std::optional<TracIkSolveType> tracik_type;
  std::string solve_type_field;
};

namespace {

Field<SolverBuild> SolverNameField() {
  return {"solver", "the label", "the registered solver: " + SolverNameList(), nullptr};
}

const Section<SolverBuild>& FamilySection(SolverFamily family) {
  switch (family) {
    case SolverFamily::kKdl: return KdlSection();
    case SolverFamily::kTracIk: return TracIkSection();
    case SolverFamily::kSrs: break;
  }
  return SrsSection();
}

}  // namespace

planner::SolverRunSpec ParseSolver(Ctx& ctx, const std::string& label, const YAML::Node& options,
                                   const std::string& field, const IkOptions& ik, double srs_tolerance_m) {
  const Doc& doc = ctx.doc;
  const YAML::Node opts = options.IsDefined() && !options.IsNull() ? options : YAML::Node(YAML::NodeType::Map);
  if (!opts.IsMap()) doc.Fail(field, "expected a map of solver options ({} for the defaults), got " + internal::Describe(opts));
  SolverBuild b;
  b.requested = label;
  std::string name_field = field;
  if (Has(opts, "solver")) {
    name_field = Join(field, "solver");
    b.requested = internal::Text(doc, Child(opts, "solver"), name_field);
  }
  const SolverSpec* spec = FindSolver(b.requested);
  if (!spec) doc.Fail(name_field, "unknown solver '" + b.requested + "' (expected one of: " + SolverNameList() + ")");
  FamilySection(spec->family).Read(ctx, opts, field, &b);
  SolverConfig c = b.config;
  switch (spec->family) {
    case SolverFamily::kKdl: c.name = spec->name; break;
    case SolverFamily::kTracIk: {
      const TracIkSolveType type = b.tracik_type.value_or(spec->tracik_type);
      if (b.tracik_type && spec->tracik_type != TracIkSolveType::kSpeed && type != spec->tracik_type) {
        doc.Fail(b.solve_type_field, "expected " + std::string(to_string(spec->tracik_type)) + " (the solve type of " +
                                         spec->name + "), got " + to_string(type));
      }
      c.name = TracIkSolverName(type);
      break;
    }
    case SolverFamily::kSrs: {
      if (!c.srs.epsilon_tol_m) c.srs.epsilon_tol_m = ik.position_tolerance_m;
      const bool exact = b.exact.value_or(spec->srs_exact);
      const bool fallback = b.fallback.value_or(spec->srs_fallback);
      c.srs.exact_fixed_point = exact;
      c.srs.structure_tolerance_m = srs_tolerance_m;
      c.name = SrsSolverName(exact, fallback);
      break;
    }
  }
  return {label, c, b.q0_auto};
}

namespace {

bool IsLabel(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_';
  });
}

}  // namespace

const Section<SolverBuild>& KdlSection() {
  static const Section<SolverBuild> s{{
      SolverNameField(),
      {"max_iterations", Int(KdlSolverOptions{}.max_iterations), "KDL's Newton iterations",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SolverBuild* b) {
         b->config.kdl.max_iterations = static_cast<int>(internal::Integer(c.doc, n, f, 1));
       }},
      Ranged(planner::kToleranceRange, Field<SolverBuild>{"eps", "min(position_m, rotation_rad)", "KDL's eps on each twist component",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SolverBuild* b) {
         b->config.kdl.eps = internal::NumberIn(c.doc, n, f, planner::kToleranceRange);
       }}),
  }};
  return s;
}

const Section<SolverBuild>& TracIkSection() {
  static const Section<SolverBuild> s{{
      SolverNameField(),
      Ranged(planner::kTracIkTimeoutMsRange, Field<SolverBuild>{"timeout_ms", Num(1e3 * TracIkOptions{}.timeout_s), "time budget per point",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SolverBuild* b) {
         b->config.tracik.timeout_s = 1e-3 * internal::NumberIn(c.doc, n, f, planner::kTracIkTimeoutMsRange);
       }}),
      {"max_work", Int(*TracIkOptions{}.max_work),
       "cap on a solve's work (Newton steps + SQP evaluations): a budget independent of the machine's speed (with "
       "`workers: 1`, bit-reproducible); the solve ends at the cap or the timeout, whichever comes first",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SolverBuild* b) {
         b->config.tracik.max_work = static_cast<int>(internal::Integer(c.doc, n, f, 1, 1'000'000'000));
       }},
      {"solve_type", "from the name (`tracik` = speed)", "`speed`, `distance`, `manip1`, `manip2`; must agree with the name",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SolverBuild* b) {
         const std::string type = internal::Choice(c.doc, n, f, {"speed", "distance", "manip1", "manip2"});
         b->tracik_type = type == "speed" ? TracIkSolveType::kSpeed
                          : type == "distance" ? TracIkSolveType::kDistance
                          : type == "manip1" ? TracIkSolveType::kManip1
                                             : TracIkSolveType::kManip2;
         b->solve_type_field = f;
       }},
      {"seed", Int(static_cast<long long>(TracIkOptions{}.seed)) + " (0x7AC1C0DE)", "seed of the random restarts (re-seeded every solve)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SolverBuild* b) {
         b->config.tracik.seed = static_cast<std::uint64_t>(internal::Integer(c.doc, n, f, 0, 0x7FFFFFFFFFFFFFFFLL));
       }},
      {"workers", Int(TracIkOptions{}.workers), "1 = one thread, deterministic; 2 = one helper thread",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SolverBuild* b) {
         const long long w = internal::Integer(c.doc, n, f, 1);
         if (w > 2) c.doc.Fail(f, "expected 1 or 2, got " + internal::Describe(n));
         b->config.tracik.workers = static_cast<int>(w);
       }},
  }};
  return s;
}

const Section<SolverBuild>& SrsSection() {
  static const Section<SolverBuild> s{{
      SolverNameField(),
      {"q0", "zeros",
       "q0 of the first mapping (a joint list like `initial_joints`), or `auto`: the q0 whose path keeps the largest "
       "minimum clearance to the scene (a search over the elbow's swivel; needs `scene`)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SolverBuild* b) {
         if (n.IsScalar() && n.Scalar() == "auto") {
           b->q0_auto = true;
         } else {
           b->config.srs.q0 = Joints(c, n, f, true);
         }
       }},
      {"eps1", Num(SrsSolverOptions{}.eps1), "ε1 of Eq. (14)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SolverBuild* b) {
         b->config.srs.eps1 = internal::Positive(c.doc, n, f);
       }},
      Ranged(planner::kToleranceRange, Field<SolverBuild>{"epsilon_tol_m", "`tolerances.position_m`", "ε_tol of h and the bound of E (Eq. 39)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SolverBuild* b) {
         b->config.srs.epsilon_tol_m = internal::NumberIn(c.doc, n, f, planner::kToleranceRange);
       }}),
      Ranged(planner::kLengthRange, Field<SolverBuild>{"fixed_point_tol_m", Num(SrsSolverOptions{}.fixed_point_tol_m) + " (the paper's rule)",
       "keep iterating h until the elbow moves less than this",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SolverBuild* b) {
         b->config.srs.fixed_point_tol_m = internal::NumberIn(c.doc, n, f, planner::kLengthRange);
       }}),
      {"exact_fixed_point", YesNo(SrsSolverOptions{}.exact_fixed_point) + " (true for `srs_exact*`)",
       "take h's limit point in closed form",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SolverBuild* b) { b->exact = internal::Bool(c.doc, n, f); }},
      {"max_iterations", "4 l2 l3 / (2 (l2 + l3) ε_tol) + 2,000,000",
       "iteration cap of h per initial state (2,409,757 on the iiwa 14 at 1e-6)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SolverBuild* b) {
         b->config.srs.max_iterations = static_cast<int>(internal::Integer(c.doc, n, f, 1, 1'000'000'000));
       }},
      {"max_total_iterations", Int(kSrsTotalCapStarts) + " x the derived `max_iterations`",
       "iteration cap of h over q0 and every fallback initial state of one solve (4,819,514 on the iiwa 14 at 1e-6)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SolverBuild* b) {
         b->config.srs.max_total_iterations = static_cast<int>(internal::Integer(c.doc, n, f, 1, 1'000'000'000));
       }},
      {"refine_on_model", "true for an arm that is SRS only within `robot.srs_tolerance_mm`, else false",
       "beyond the paper: damped Newton steps on the URDF's own kinematics from the SRS answer, holding its "
       "swivel, until the answer meets `tolerances` on the URDF's arm (docs/solvers.md)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SolverBuild* b) {
         b->config.srs.refine_on_model = internal::Bool(c.doc, n, f);
       }},
      {"omit_from_distance", "[]", "joint numbers (1..7) left out of Eq. (41)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SolverBuild* b) {
         if (!n.IsSequence()) c.doc.Fail(f, "expected a list of joint numbers 1..7, got " + internal::Describe(n));
         for (std::size_t i = 0; i < n.size(); ++i) {
           const long long j = internal::Integer(c.doc, n[i], Index(f, i), 1);
           if (j > 7) c.doc.Fail(Index(f, i), "expected a joint number 1..7, got " + internal::Describe(n[i]));
           b->config.srs.omit_from_distance[static_cast<std::size_t>(j - 1)] = true;
         }
       }},
      {"coupled_sum_2pi_shifts", YesNo(SrsSolverOptions{}.coupled_sum_2pi_shifts),
       "beyond the paper: g also tries the 2π shifts of a coupled sum (Eqs. 22-37); false = the paper's principal value, sum in [-π, π]",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SolverBuild* b) {
         b->config.srs.coupled_sum_2pi_shifts = internal::Bool(c.doc, n, f);
       }},
      {"fallback", "false (true for `srs*_fallback`)", "retry from the default fallback q0s when q0 fails",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SolverBuild* b) { b->fallback = internal::Bool(c.doc, n, f); }},
  }};
  return s;
}

std::vector<planner::SolverRunSpec> Solvers(Ctx& ctx, const YAML::Node& node, const IkOptions& ik,
                                            double srs_tolerance_m, const std::vector<std::string>& selection) {
  const Doc& doc = ctx.doc;
  if (!node.IsDefined()) doc.Fail("solvers", "missing (expected a map of solver labels to options, e.g. {kdl: {}, srs: {}})");
  if (!node.IsMap() || node.size() == 0) {
    doc.Fail("solvers", "expected a map of solver labels to options, e.g. {kdl: {}, srs: {}}, got " + internal::Describe(node));
  }
  std::vector<planner::SolverRunSpec> all;
  std::set<std::string> seen;
  for (const auto& kv : node) {
    const std::string label = kv.first.IsScalar() ? kv.first.Scalar() : std::string();
    if (!IsLabel(label)) {
      doc.Fail("solvers", "expected labels of lower-case letters, digits and '_', got " + internal::Describe(kv.first));
    }
    if (!seen.insert(label).second) doc.Fail("solvers." + label, "duplicate key");
    all.push_back(ParseSolver(ctx, label, kv.second, "solvers." + label, ik, srs_tolerance_m));
  }
  if (selection.empty()) return all;
  std::vector<planner::SolverRunSpec> chosen;
  std::vector<std::string> labels;
  for (const auto& e : all) labels.push_back(e.label);
  for (const auto& name : selection) {
    auto it = std::find_if(all.begin(), all.end(), [&](const planner::SolverRunSpec& e) { return e.label == name; });
    if (it != all.end()) {
      chosen.push_back(*it);
    } else if (FindSolver(name)) {
      chosen.push_back(ParseSolver(ctx, name, YAML::Node(), "solvers." + name, ik, srs_tolerance_m));
    } else {
      throw ScenarioError("--solvers: '" + name + "' is neither a solver of " + doc.file() + " (" + Joined(labels) +
                          ") nor a known solver (" + SolverNameList() + ")");
    }
  }
  return chosen;
}

}  // namespace srsplan::scenario::internal
