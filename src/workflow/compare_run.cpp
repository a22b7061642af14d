#include "workflow/compare_run.h"

#include "algebra/errors.h"

namespace rgeso::workflow {

CompareRun run_compare(const CompareRequest& q) {
  const comparison::Context& c = q.context;
  const ClosedLoop rgeso(c.structure, c.rgeso);
  CompareRun run;
  if (q.methods) {
    run.rows = comparison::compare(c, *q.methods);
    run.band_fractions = comparison::band_fractions(c);
    run.analysis = analyse(rgeso);
  } else {
    run.observers = comparison::compare_observers(rgeso, c.disturbances, c.spec);
    run.analysis = run.observers->entries.back().analysis;
  }
  run.constraints = evaluate_constraints(rgeso, run.analysis, c.spec, q.resonance_frequencies);
  return run;
}

bool CompareRun::ok() const {
  bool ok = all_satisfied(constraints);
  for (const auto& r : rows) ok = ok && r.stable;
  if (observers)
    for (const auto& e : observers->entries) ok = ok && e.analysis.poles.stable;
  return ok;
}

std::vector<std::string> split_methods(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : s + ",") {
    if (ch == ',') {
      if (cur.empty()) throw InvalidArgument("methods", "a comma-separated list of method names, got \"" + s + "\"");
      out.push_back(cur);
      cur.clear();
    } else if (ch != ' ') {
      cur += ch;
    }
  }
  return out;
}

}  // namespace rgeso::workflow
