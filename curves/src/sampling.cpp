#include "coons/curves/sampling.h"

#include <cmath>

#include "coons/curves/bspline_ops.h"
#include "format.h"

namespace coons::curves {

using detail::FormatNumber;
using detail::Invalid;

namespace {

bool Flat(const BezierCurve& b, const SampleOptions& o) {
  const auto& P = b.ControlPoints();
  const Vec3 a = P.front(), c = P.back();
  const Vec3 chord = c - a;
  const double len = glm::length(chord);
  for (const auto& q : P) {
    const double d = len > 0 ? glm::length(glm::cross(q - a, chord)) / len : glm::length(q - a);
    if (d > o.chordalTolerance) return false;
  }
  // Turning of the control polygon bounds the turning of the tangent.
  double turn = 0;
  Vec3 prev(0.0);
  for (size_t i = 1; i < P.size(); ++i) {
    const Vec3 leg = P[i] - P[i - 1];
    if (glm::length(leg) == 0) continue;
    if (glm::length(prev) > 0)
      turn += std::atan2(glm::length(glm::cross(prev, leg)), glm::dot(prev, leg));
    prev = leg;
  }
  return turn <= o.angularTolerance;
}

void Recurse(const BezierCurve& b, double t0, double t1, int depth, const SampleOptions& o,
             CurveSamples& out) {
  if (depth >= o.maxDepth || Flat(b, o)) {
    out.params.push_back(t1);
    out.points.push_back(b.ControlPoints().back());
    return;
  }
  auto h = b.Split(0.5).value();
  const double m = 0.5 * (t0 + t1);
  Recurse(h.first, t0, m, depth + 1, o, out);
  Recurse(h.second, m, t1, depth + 1, o, out);
}

}  // namespace

Result<CurveSamples> SampleAdaptive(const BSplineCurve& curve, const SampleOptions& o) {
  if (!(o.chordalTolerance > 0) || !std::isfinite(o.chordalTolerance))
    return Invalid("chordal tolerance (" + FormatNumber(o.chordalTolerance) + ") is not > 0");
  if (!(o.angularTolerance > 0) || !std::isfinite(o.angularTolerance))
    return Invalid("angular tolerance (" + FormatNumber(o.angularTolerance) + ") is not > 0");
  if (o.maxDepth < 0 || o.maxDepth > 60)
    return Invalid("maxDepth (" + std::to_string(o.maxDepth) + ") outside [0, 60]");
  CurveSamples out;
  const auto pieces = DecomposeToBezier(curve);
  out.params.push_back(pieces.front().t0);
  out.points.push_back(pieces.front().curve.ControlPoints().front());
  for (const auto& p : pieces) Recurse(p.curve, p.t0, p.t1, 0, o, out);
  return out;
}

}  // namespace coons::curves
