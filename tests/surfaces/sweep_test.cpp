#include "coons/surfaces/sweep.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "coons/curves/conics.h"
#include "coons/curves/curve_analysis.h"
#include "coons/curves/fitting.h"
#include "coons/surfaces/loft.h"
#include "surface_test_util.h"

namespace coons::surfaces {
namespace {

using curves::BSplineCurve;
using kernel::Vec3;
using testing::Lcg;
constexpr double kPi = std::numbers::pi;

BSplineCurve Helix() {
  std::vector<Vec3> pts;
  for (int i = 0; i <= 64; ++i) {
    const double t = 4 * kPi * i / 64;
    pts.push_back(Vec3(2 * std::cos(t), 2 * std::sin(t), t / (2 * kPi)));
  }
  return curves::InterpolatePoints(pts, 3).value();
}

TEST(Sweep, SectionsArePerpendicularToThePathAndErrorFallsAsH4) {
  const BSplineCurve path = Helix();
  const BSplineCurve profile = curves::Circle(Vec3(0), Vec3(0, 0, 1), 0.25).value();
  SweepOptions o;
  o.sections = 32;
  const ApproximateSurface a = Sweep(profile, path, o).value();
  o.sections = 64;
  const ApproximateSurface b = Sweep(profile, path, o).value();
  std::printf("sweep maxError: 32 sections %.3g, 64 sections %.3g\n", a.maxError, b.maxError);
  EXPECT_LT(a.maxError, 5e-3);
  EXPECT_LT(b.maxError, a.maxError / 8);  // h^4 would give 16
  // At the section parameters the surface is the framed profile: every point at distance
  // 0.25 from the path point, in the plane perpendicular to the tangent.
  const auto& s = b.surface;
  const curves::Interval d = path.Domain();
  for (int k = 0; k < 64; k += 7) {
    const double t = d.t0 + d.Length() * k / 63;
    const auto der = path.Derivatives(t, 1).value();
    const Vec3 tangent = glm::normalize(der[1]);
    for (int i = 0; i <= 20; ++i) {
      const Vec3 p = s.Point(i / 20.0, t, DomainPolicy::kClamp).value();
      EXPECT_NEAR(glm::length(p - der[0]), 0.25, 1e-9);
      EXPECT_NEAR(glm::dot(p - der[0], tangent), 0, 1e-9);
    }
    // The profile's local x and y axes (circle parameters 0 and 1/4) map to an orthonormal
    // pair (N, B) scaled by the radius, both perpendicular to T.
    const Vec3 n = (s.Point(0, t, DomainPolicy::kClamp).value() - der[0]) / 0.25;
    const Vec3 b = (s.Point(0.25, t, DomainPolicy::kClamp).value() - der[0]) / 0.25;
    EXPECT_NEAR(glm::length(n), 1, 1e-9);
    EXPECT_NEAR(glm::length(b), 1, 1e-9);
    EXPECT_NEAR(glm::dot(n, b), 0, 1e-9);
    EXPECT_NEAR(glm::dot(glm::cross(tangent, n), b), 1, 1e-9);  // right-handed (T, N, B)
  }
  // Everywhere else the surface stays within the measured error of the exact tube (distance
  // 0.25 from the path, measured with the path's closest point).
  Lcg g;
  for (int k = 0; k < 100; ++k) {
    const Vec3 p = s.Point(g.Next(), d.t0 + d.Length() * g.Next()).value();
    const double dist = curves::ClosestPointOn(path, p).value().distance;
    EXPECT_NEAR(dist, 0.25, 2 * b.maxError + 1e-9);
  }
  o.sections = 1;
  EXPECT_FALSE(Sweep(profile, path, o).ok());
}

TEST(TwistedExtrude, FollowsTheRotatingSegmentAndZeroTwistIsExact) {
  const BSplineCurve seg =
      BSplineCurve::Create(1, {0, 0, 1, 1}, {Vec3(1, 0, 0), Vec3(2, 0, 0)}).value();
  const ApproximateSurface a = TwistedExtrude(seg, Vec3(0), Vec3(0, 0, 1), kPi, 16).value();
  std::printf("twisted extrusion maxError (pi, 16 sections): %.3g\n", a.maxError);
  EXPECT_LT(a.maxError, 1e-3);
  Lcg g;
  for (int k = 0; k < 200; ++k) {
    const double u = g.Next(), v = g.Next();
    const double r = 1 + u, ang = kPi * v;
    const Vec3 exact(r * std::cos(ang), r * std::sin(ang), v);
    EXPECT_LT(glm::length(a.surface.Point(u, v).value() - exact), 2 * a.maxError + 1e-12);
  }
  // At the section parameters v = k / 15 it is exact.
  for (int k = 0; k < 16; ++k) {
    const double v = k / 15.0, ang = kPi * v;
    EXPECT_LT(glm::length(a.surface.Point(0.5, v).value() -
                          Vec3(1.5 * std::cos(ang), 1.5 * std::sin(ang), v)),
              1e-12);
  }
  const ApproximateSurface z = TwistedExtrude(seg, Vec3(0), Vec3(0, 0, 1), 0, 4).value();
  EXPECT_LT(z.maxError, 1e-14);
  EXPECT_FALSE(TwistedExtrude(seg, Vec3(0), Vec3(0), 1).ok());
  EXPECT_FALSE(TwistedExtrude(seg, Vec3(0), Vec3(0, 0, 1), std::nan("")).ok());
}

}  // namespace
}  // namespace coons::surfaces
