// Planar convex hulls (Graham scan) and the position of the origin relative to a hull,
// the geometric core of the value-set test (56)-(57).
//
// Conventions: points are complex numbers (x = real part, y = imaginary part); hull
// vertices are returned counter-clockwise, starting at the lowest (then leftmost)
// point. One collinearity rule everywhere: a point on a hull edge (a non-left turn
// within the relative tolerance) is not a vertex. Duplicates (within the relative
// tolerance times the point set's scale) are removed first. Degenerate hulls are a
// single point or a segment (two vertices).
#pragma once

#include <vector>

#include "algebra/polynomial.h"

namespace rgeso::robust {

enum class HullKind { empty, point, segment, polygon };

struct Hull {
  std::vector<cplx> vertices;  // counter-clockwise, no three collinear
  HullKind kind = HullKind::empty;
};

struct HullOptions {
  double relative_tolerance = 1e-13;  // duplicates and collinearity, relative to the largest |point - pivot|
};

// Graham scan: pivot = lowest y (then lowest x), the rest sorted by polar angle about
// the pivot (ties by distance), then the left-turn scan. Throws InvalidArgument for
// non-finite points.
Hull convex_hull(const std::vector<cplx>& points, const HullOptions& opt = {});

// Signed distance of the origin to the hull: positive outside (the distance to the
// hull), negative inside (minus the distance to the boundary), zero on the boundary.
// For a point or segment hull the distance is never negative.
struct OriginMargin {
  double margin = 0.0;  // signed distance
  cplx nearest;         // nearest hull point to the origin (boundary point when inside)
};
OriginMargin origin_margin(const Hull& hull);

// True when the origin is outside the hull by more than `tolerance` (>= 0): the
// certified form of 0 not in conv(points) (56).
bool excludes_origin(const Hull& hull, double tolerance);

// Largest angular gap (radians, in [0, 2 pi]) between the arguments of the points as
// seen from the origin; > pi exactly when the origin is outside their hull (for points
// that are not the origin). Returns 2 pi for a single direction. Used as the paper-
// scale-free check of the hull test (docs/robust.md: about 3.78 rad for the VCM at +-10 %).
double largest_angular_gap(const std::vector<cplx>& points);

}  // namespace rgeso::robust
