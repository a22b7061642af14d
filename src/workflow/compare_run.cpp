#include "workflow/compare_run.h"

#include "algebra/errors.h"

namespace rgeso::workflow {

CompareRun run_compare(const CompareRequest& request) {
  const comparison::Context& c = request.context;
  const ClosedLoop rgeso(c.structure, c.rgeso);
  CompareRun run;
  if (request.methods) {
    run.rows = comparison::compare(c, *request.methods);
    run.band_fractions = comparison::band_fractions(c);
    run.analysis = analyse(rgeso);
  } else {
    run.observers = comparison::compare_observers(rgeso, c.disturbances, c.spec);
    run.analysis = run.observers->entries.back().analysis;
  }
  run.constraints = evaluate_constraints(rgeso, run.analysis, c.spec, request.resonance_frequencies);
  return run;
}

bool CompareRun::ok() const {
  bool ok = all_satisfied(constraints);
  for (const auto& r : rows) ok = ok && r.stable;
  if (observers)
    for (const auto& e : observers->entries) ok = ok && e.analysis.poles.stable;
  return ok;
}

std::vector<std::string> split_methods(const std::string& list) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : list + ",") {
    if (ch == ',') {
      if (cur.empty()) throw InvalidArgument("methods", "a comma-separated list of method names, got \"" + list + "\"");
      out.push_back(cur);
      cur.clear();
    } else if (ch != ' ') {
      cur += ch;
    }
  }
  return out;
}

}  // namespace rgeso::workflow
