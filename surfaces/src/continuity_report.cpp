#include "coons/surfaces/continuity_report.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

#include "coons/kernel/format.h"

namespace coons::surfaces {

namespace {

using kernel::FormatNumber;
using kernel::Vec3;

constexpr double kDegrees = 180.0 / 3.14159265358979323846;
// A vector shorter than this times the patch size is zero; an edge tangent and a cross
// derivative closer than this (as a sine) are parallel: the normal there is degenerate.
constexpr double kZeroRelative = 1e-12;
constexpr double kParallelSine = 1e-8;

// One side of the edge at one sample, in the patch's normalized parameters.
struct SideSample {
  Vec3 p{0.0}, e{0.0}, d{0.0};  // point, along-edge derivative, inward cross derivative
  Vec3 w{0.0};                  // unit inward perpendicular in the tangent plane
  bool wDefined = false, limit = false;
  std::optional<double> curvature;  // normal curvature along w, normal e x w
};

// |v| and v / |v| scaled by the largest component first: no overflow for points near 1e308.
double Len(const Vec3& v) {
  const double m = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  if (!(m > 0) || !std::isfinite(m)) return std::isfinite(m) ? 0.0 : m;
  return m * glm::length(v / m);
}
Vec3 Unit(const Vec3& v) {
  const double l = Len(v);
  return l > 0 && std::isfinite(l) ? v / l : Vec3(0.0);
}
// A quotient that is a number, or nothing (0/0, inf/inf).
std::optional<double> Finite(double v) {
  if (std::isnan(v)) return std::nullopt;
  return v;
}

// Normal curvature of the patch along the unit tangent w, with unit normal n. The derivatives
// are divided by the size of the first ones so that the fundamental forms cannot overflow.
std::optional<double> NormalCurvature(const std::vector<Vec3>& ders, Vec3 w, Vec3 n) {
  const double scale = std::max(Len(ders[3]), Len(ders[1]));
  if (!(scale > 0) || !std::isfinite(scale)) return std::nullopt;
  const Vec3 su = ders[3] / scale, sv = ders[1] / scale, suu = ders[6] / scale,
             suv = ders[4] / scale, svv = ders[2] / scale;
  const double e = glm::dot(su, su), f = glm::dot(su, sv), g = glm::dot(sv, sv);
  const double det = e * g - f * f;
  if (!(det > kParallelSine * kParallelSine * e * g) || det <= 0) return std::nullopt;
  const double bu = glm::dot(w, su), bv = glm::dot(w, sv);
  const double alpha = (g * bu - f * bv) / det, beta = (e * bv - f * bu) / det;
  const double k =
      glm::dot(alpha * alpha * suu + 2 * alpha * beta * suv + beta * beta * svv, n) / scale;
  if (!std::isfinite(k)) return std::nullopt;
  return k;
}

Result<SideSample> EvaluateSide(const BSplineSurface& s, PatchSide side, double t, double scale) {
  const kernel::Vec2 uv = EdgeUV(s, side, t);
  COONS_ASSIGN_OR_RETURN(std::vector<Vec3> ders,
                         s.Derivatives(uv.x, uv.y, 2, DomainPolicy::kClamp));
  const double lu = s.DomainU().t1 - s.DomainU().t0, lv = s.DomainV().t1 - s.DomainV().t0;
  const Vec3 su = ders[3] * lu, sv = ders[1] * lv, suv = ders[4] * lu * lv;
  SideSample out;
  out.p = ders[0];
  Vec3 e1, d1;
  const bool alongV = side == PatchSide::kU0 || side == PatchSide::kU1;
  const double sign = side == PatchSide::kU0 || side == PatchSide::kV0 ? 1.0 : -1.0;
  if (alongV) {
    out.e = sv, e1 = ders[2] * lv * lv, out.d = sign * su, d1 = sign * suv;
  } else {
    out.e = su, e1 = ders[6] * lu * lu, out.d = sign * sv, d1 = sign * suv;
  }
  const double zero = kZeroRelative * scale;
  // Towards the inside of the edge from the end it is nearest to: the sign of the limit.
  const double inward = t < 0.5 ? 1.0 : -1.0;
  const double le = Len(out.e), ld = Len(out.d);
  // Unit vectors throughout: |n| is the sine between the edge and the cross derivative.
  const Vec3 e = le > zero ? Unit(out.e) : Unit(inward * e1);
  Vec3 n = ld > zero ? glm::cross(e, Unit(out.d)) : Vec3(0.0);
  if (!(Len(n) > kParallelSine)) {
    // The limit normal n' = e' x d + e x d', each factor divided by its pair's size.
    const double es = std::max(le, Len(e1)), ds = std::max(ld, Len(d1));
    n = Vec3(0.0);
    if (es > 0 && ds > 0 && std::isfinite(es) && std::isfinite(ds))
      n = inward * (glm::cross(e1 / es, out.d / ds) + glm::cross(out.e / es, d1 / ds));
    out.limit = true;
    // An interior degenerate point has opposite one-sided limits: no direction there.
    if ((t > 0.0 && t < 1.0) || !(Len(n) > kParallelSine)) n = Vec3(0.0);
  }
  const Vec3 w = glm::cross(Unit(n), e);
  const double lw = Len(w);
  if (Len(e) > 0.5 && lw > kParallelSine) {
    out.w = w / lw;
    out.wDefined = true;
    if (!out.limit) out.curvature = NormalCurvature(ders, out.w, Unit(glm::cross(e, out.w)));
  }
  return out;
}

// All measured quantities at one sample; a quantity that is undefined there is nullopt.
struct Sample {
  double gap = 0.0, cross = 0.0;
  std::optional<double> crossRelative, ratio, angle, curvature;
  Vec3 da{0.0}, db{0.0};
  bool limit = false;
};

class EdgeSampler {
 public:
  EdgeSampler(const BSplineSurface& a, const BSplineSurface& b, const SharedEdge& e,
              double kappaFloor)
      : a_(a), b_(b), e_(e), kappaFloor_(kappaFloor) {
    scaleA_ = Len(a.ControlBox().Size());
    scaleB_ = Len(b.ControlBox().Size());
  }

  Result<Sample> At(double t) const {
    Result<SideSample> ra = EvaluateSide(a_, e_.a.side, t, scaleA_);
    if (!ra.ok()) return Named(e_.a, ra.error());
    Result<SideSample> rb = EvaluateSide(b_, e_.b.side, OtherEdgeParameter(e_, t), scaleB_);
    if (!rb.ok()) return Named(e_.b, rb.error());
    const SideSample& sa = *ra;
    const SideSample& sb = *rb;
    Sample s;
    s.gap = Len(sa.p - sb.p);
    s.da = sa.d, s.db = sb.d;
    s.cross = Len(sa.d + sb.d);
    const double la = Len(sa.d), lb = Len(sb.d);
    const double zero = kZeroRelative * std::max(scaleA_, scaleB_);
    if (std::max(la, lb) > zero) s.crossRelative = Finite(s.cross / std::max(la, lb));
    if (la > zero && lb > zero) s.ratio = Finite(la / lb);
    s.limit = sa.limit || sb.limit;
    if (sa.wDefined && sb.wDefined) {
      s.angle = std::atan2(Len(glm::cross(sa.w, sb.w)), -glm::dot(sa.w, sb.w)) * kDegrees;
      if (sa.curvature && sb.curvature) {
        // b's normal e_b x w_b is -sigma times a's (w_b ~ -w_a, e_b = sigma e_a): flip it so
        // both curvatures are signed against the same side.
        const double sigma = e_.reversed ? -1.0 : 1.0;
        const double kb = -sigma * *sb.curvature, ka = *sa.curvature;
        s.curvature = std::abs(ka - kb) / std::max({std::abs(ka), std::abs(kb), kappaFloor_});
      }
    }
    return s;
  }

 private:
  static Error Named(const EdgeRef& r, const Error& e) {
    return Error(e.code(), r.ToString() + ": " + e.message());
  }
  const BSplineSurface& a_;
  const BSplineSurface& b_;
  const SharedEdge& e_;
  double kappaFloor_, scaleA_ = 1.0, scaleB_ = 1.0;
};

// Normalized breakpoints of the edge's free direction on both sides, in a's edge parameter.
std::vector<double> Breakpoints(const BSplineSurface& a, const BSplineSurface& b,
                                const SharedEdge& e) {
  std::vector<double> out = {0.0, 1.0};
  auto add = [&](const BSplineSurface& s, PatchSide side, bool flip) {
    const bool alongU = side == PatchSide::kV0 || side == PatchSide::kV1;
    const std::vector<double>& k = alongU ? s.KnotsU() : s.KnotsV();
    const Interval d = alongU ? s.DomainU() : s.DomainV();
    for (double x : k) {
      if (x <= d.t0 || x >= d.t1) continue;
      const double t = (x - d.t0) / (d.t1 - d.t0);
      out.push_back(flip ? 1.0 - t : t);
    }
  };
  add(a, e.a.side, false);
  add(b, e.b.side, e.reversed);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end(),
                        [](double x, double y) { return std::abs(x - y) < 1e-12; }),
            out.end());
  return out;
}

// The largest value of f near ts[i] (its neighbours bracket the search): golden section.
EdgeMaximum Refine(const std::vector<double>& ts, size_t i, double best,
                   const std::function<std::optional<double>(double)>& f) {
  EdgeMaximum m{best, ts[i]};
  double lo = ts[i > 0 ? i - 1 : i], hi = ts[i + 1 < ts.size() ? i + 1 : i];
  if (hi <= lo) return m;
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  auto value = [&](double t) {
    std::optional<double> v = f(t);
    if (v && *v > m.value) m = {*v, t};
    return v.value_or(-1.0);
  };
  double x1 = hi - r * (hi - lo), x2 = lo + r * (hi - lo);
  double f1 = value(x1), f2 = value(x2);
  for (int it = 0; it < 40 && hi - lo > 1e-12; ++it) {
    if (f1 < f2) {
      lo = x1, x1 = x2, f1 = f2, x2 = lo + r * (hi - lo), f2 = value(x2);
    } else {
      hi = x2, x2 = x1, f2 = f1, x1 = hi - r * (hi - lo), f1 = value(x1);
    }
  }
  return m;
}

Result<EdgeContinuity> MeasureEdge(const BSplineSurface& a, const BSplineSurface& b,
                                   const SharedEdge& edge, const ContinuityOptions& o,
                                   double gapTol, double kappaFloor) {
  EdgeSampler sampler(a, b, edge, kappaFloor);
  std::vector<double> ts;
  const std::vector<double> breaks = Breakpoints(a, b, edge);
  for (size_t s = 0; s + 1 < breaks.size(); ++s)
    for (int k = 0; k < o.samplesPerSpan; ++k)
      ts.push_back(breaks[s] + (breaks[s + 1] - breaks[s]) * k / o.samplesPerSpan);
  ts.push_back(1.0);

  std::vector<Sample> samples;
  for (double t : ts) {
    COONS_ASSIGN_OR_RETURN(Sample s, sampler.At(t));
    samples.push_back(s);
  }
  EdgeContinuity r;
  r.edge = edge;
  r.samples = static_cast<int>(samples.size());
  // The best constant k of d_a = -k d_b: minimizes sum |d_a + k d_b|^2.
  double num = 0.0, den = 0.0, size = 0.0;
  for (const Sample& s : samples) size = std::max({size, Len(s.da), Len(s.db)});
  if (size > 0 && std::isfinite(size)) {
    for (const Sample& s : samples) {
      num -= glm::dot(s.da / size, s.db / size);
      den += glm::dot(s.db / size, s.db / size);
    }
  }
  r.bestRatio = den > 0 && std::isfinite(num / den) ? std::max(0.0, num / den) : 0.0;
  const double k = r.bestRatio;
  auto scaled = [k](const Sample& s) -> std::optional<double> {
    const double m = std::max(Len(s.da), k * Len(s.db));
    if (!(m > 0)) return std::nullopt;
    return Finite(Len(s.da + k * s.db) / m);
  };

  using Getter = std::function<std::optional<double>(const Sample&)>;
  auto maximum = [&](const Getter& get) -> EdgeMaximum {
    size_t best = 0;
    std::optional<double> bestValue;
    for (size_t i = 0; i < samples.size(); ++i) {
      std::optional<double> v = get(samples[i]);
      if (v && (!bestValue || *v > *bestValue)) bestValue = v, best = i;
    }
    if (!bestValue) return {};
    return Refine(ts, best, *bestValue, [&](double t) -> std::optional<double> {
      Result<Sample> s = sampler.At(t);
      return s.ok() ? get(*s) : std::nullopt;
    });
  };
  r.gap = maximum([](const Sample& s) { return s.gap; });
  r.angleDegrees = maximum([](const Sample& s) { return s.angle; });
  r.crossMismatch = maximum([](const Sample& s) { return s.cross; });
  r.crossMismatchRelative = maximum([](const Sample& s) { return s.crossRelative; });
  r.scaledMismatchRelative = maximum(scaled);
  r.curvatureRelative = maximum([](const Sample& s) { return s.curvature; });
  bool anyAngle = false, first = true;
  for (const Sample& s : samples) {
    r.limitNormalSamples += s.limit;
    r.skippedSamples += !s.angle || !s.curvature;
    anyAngle |= s.angle.has_value();
    if (!s.ratio) continue;
    r.ratioMin = first ? *s.ratio : std::min(r.ratioMin, *s.ratio);
    r.ratioMax = first ? *s.ratio : std::max(r.ratioMax, *s.ratio);
    first = false;
  }
  if (r.gap.value <= gapTol) {
    r.level = Continuity::kC0;
    if (anyAngle && r.angleDegrees.value <= o.angleDegrees) {
      r.level = Continuity::kG1;
      r.scaledC1 = k > 0 && r.scaledMismatchRelative.value <= o.crossRelative;
      r.g2 = r.curvatureRelative.value <= o.curvatureRelative;
      if (r.crossMismatchRelative.value <= o.crossRelative) r.level = Continuity::kC1;
    }
  }
  return r;
}

Status CheckOptions(const ContinuityOptions& o) {
  auto bad = [](const std::string& what, double v) {
    return Error(ErrorCode::kInvalidArgument,
                 what + " must be finite and >= 0 (got " + FormatNumber(v) + ")");
  };
  if (o.samplesPerSpan < 1 || o.samplesPerSpan > 100000)
    return Error(ErrorCode::kInvalidArgument, "samples per span must be in [1, 100000] (got " +
                                                  std::to_string(o.samplesPerSpan) + ")");
  for (auto [name, v] : {std::pair{"gap tolerance", o.gapRelative},
                         {"angle tolerance", o.angleDegrees},
                         {"cross-derivative tolerance", o.crossRelative},
                         {"curvature tolerance", o.curvatureRelative}})
    if (!std::isfinite(v) || v < 0) return bad(name, v);
  return {};
}

}  // namespace

const char* ToString(Continuity c) {
  switch (c) {
    case Continuity::kNone:
      return "none";
    case Continuity::kC0:
      return "C0";
    case Continuity::kG1:
      return "G1";
    case Continuity::kC1:
      return "C1";
  }
  return "?";
}

std::string EdgeContinuity::Verdict() const {
  std::string v = ToString(level);
  if (g2) v += " G2";
  if (scaledC1 && level == Continuity::kG1) {
    char buf[64];
    std::snprintf(buf, sizeof buf, " (C1 with k = %.6g)", bestRatio);
    v += buf;
  }
  return v;
}

int ContinuityReport::Count(Continuity level) const {
  return static_cast<int>(std::count_if(edges.begin(), edges.end(),
                                        [&](const EdgeContinuity& e) { return e.level == level; }));
}
int ContinuityReport::CountG2() const {
  return static_cast<int>(
      std::count_if(edges.begin(), edges.end(), [](const EdgeContinuity& e) { return e.g2; }));
}
int ContinuityReport::CountScaledC1() const {
  return static_cast<int>(std::count_if(edges.begin(), edges.end(), [](const EdgeContinuity& e) {
    return e.scaledC1 && e.level == Continuity::kG1;
  }));
}

Result<ContinuityReport> MeasureContinuity(const PatchNetwork& network,
                                           const ContinuityOptions& options) {
  COONS_RETURN_IF_ERROR(CheckOptions(options));
  ContinuityReport report;
  report.options = options;
  const double diagonal = network.ControlDiagonal();
  report.gapTolerance = options.gapRelative * diagonal;
  const double kappaFloor = diagonal > 0 ? 1.0 / diagonal : 1.0;
  for (const SharedEdge& e : network.SharedEdges()) {
    COONS_ASSIGN_OR_RETURN(
        EdgeContinuity m, MeasureEdge(network.Patches()[e.a.patch], network.Patches()[e.b.patch], e,
                                      options, report.gapTolerance, kappaFloor));
    report.edges.push_back(std::move(m));
  }
  return report;
}

}  // namespace coons::surfaces
