// The certified cover of v in [0, inf) for one box (docs/robust.md, "Coverage
// certificate"): the constant-term and leading-term ends, and in between a tree of
// (frequency interval, t-box) tests, each certified by the factor bound or by the hull
// of the vertex values with a continuity bound, else split. The grid's intervals are
// independent: they run on `opt.jobs` threads and are combined in frequency order with
// the budgets applied in that order, so the result does not depend on the thread count.
#pragma once

#include <optional>
#include <vector>

#include "robust/factor_bound.h"
#include "robust/robust_check.h"
#include "robust/value_set.h"

namespace rgeso::robust {

// The full-box hull at one tested frequency (the paper's plain test, for the report).
struct PlainSample {
  double v = 0.0, margin = 0.0, tolerance = 0.0, gap = 0.0;
};

// An uncovered piece: frequency interval, cause, and a box of frequencies w (rad/s)
// that holds the members it stands for (where to look for an unstable one).
struct Gap {
  double a = 0.0, b = 0.0;
  GapCause cause = GapCause::resolution;
  FrequencyBox box;
};

// What the cover reads; every pole set is computed before (read-only while threads run).
struct CoverInputs {
  const ClosedLoop& loop;
  const ValueSetEvaluator& evaluator;
  const FactorBound& factor;
  const FrequencyBox& box;
  const std::vector<cplx>& nominal_poles;
  const std::vector<std::vector<cplx>>& vertex_poles;  // closed-loop poles of box.vertex(k)
  const RobustOptions& options;
};

struct CoverResult {
  Coverage coverage;
  std::vector<PlainSample> plain;  // sorted by frequency
  std::vector<Gap> gaps;           // in frequency order
  // With options.witness_search: an unstable member found by the search started at the
  // first gaps a tree meets where refinement itself stops (depth, resolution); the cover
  // ends at the first tree (in frequency order) that finds one.
  std::optional<std::vector<double>> witness;
  std::size_t members_evaluated = 0;  // pole computations of those searches
};

CoverResult cover(const CoverInputs& in);

}  // namespace rgeso::robust
