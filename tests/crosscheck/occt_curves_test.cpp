// Cross-checks of coons::curves and coons::surfaces against OpenCASCADE 7.6 on seeded random
// curves: degrees 1-7, weights in [0.2, 5], repeated interior knots.

#include <gtest/gtest.h>

#include <GCPnts_AbscissaPoint.hxx>
#include <GeomAPI_ProjectPointOnCurve.hxx>
#include <GeomAdaptor_Curve.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_BSplineSurface.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColStd_Array2OfReal.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <algorithm>
#include <cmath>

#include "coons/curves/bspline_ops.h"
#include "coons/curves/curve_analysis.h"
#include "coons/surfaces/bspline_surface.h"
#include "curves/test_util.h"

namespace coons::curves {
namespace {

using testing::Lcg;
using testing::RandomCurve;

Vec3 V(const gp_Pnt& p) { return {p.X(), p.Y(), p.Z()}; }
Vec3 V(const gp_Vec& p) { return {p.X(), p.Y(), p.Z()}; }

void Flatten(const std::vector<double>& U, TColStd_Array1OfReal& knots,
             TColStd_Array1OfInteger& mults) {
  std::vector<double> k;
  std::vector<int> m;
  for (double u : U) {
    if (!k.empty() && k.back() == u)
      ++m.back();
    else {
      k.push_back(u);
      m.push_back(1);
    }
  }
  knots.Resize(1, static_cast<int>(k.size()), false);
  mults.Resize(1, static_cast<int>(k.size()), false);
  for (size_t i = 0; i < k.size(); ++i) {
    knots(static_cast<int>(i) + 1) = k[i];
    mults(static_cast<int>(i) + 1) = m[i];
  }
}

Handle(Geom_BSplineCurve) ToOcct(const BSplineCurve& c) {
  const int n = c.NumControlPoints();
  TColgp_Array1OfPnt poles(1, n);
  TColStd_Array1OfReal weights(1, n);
  for (int i = 0; i < n; ++i) {
    const Vec3& p = c.ControlPoints()[i];
    poles(i + 1) = gp_Pnt(p.x, p.y, p.z);
    weights(i + 1) = c.Weight(i);
  }
  TColStd_Array1OfReal knots(1, 1);
  TColStd_Array1OfInteger mults(1, 1);
  Flatten(c.Knots(), knots, mults);
  if (c.IsRational()) return new Geom_BSplineCurve(poles, weights, knots, mults, c.Degree());
  return new Geom_BSplineCurve(poles, knots, mults, c.Degree());
}

// Checks that control points (and weights) agree with OCCT's poles.
void ExpectSamePoles(const BSplineCurve& c, const Handle(Geom_BSplineCurve) & o, double size) {
  ASSERT_EQ(c.NumControlPoints(), o->NbPoles());
  ASSERT_EQ(c.Degree(), o->Degree());
  for (int i = 0; i < c.NumControlPoints(); ++i) {
    EXPECT_LE(glm::length(c.ControlPoints()[i] - V(o->Pole(i + 1))), 1e-12 * size) << i;
    EXPECT_NEAR(c.Weight(i), o->Weight(i + 1), 1e-12 * c.Weight(i));
  }
  TColStd_Array1OfReal kseq(1, o->NbKnots() + o->Degree() + 1 + o->NbPoles() - o->NbKnots());
  o->KnotSequence(kseq);
  ASSERT_EQ(static_cast<int>(c.Knots().size()), kseq.Length());
  for (int i = 0; i < kseq.Length(); ++i) EXPECT_NEAR(c.Knots()[i], kseq(i + 1), 1e-14);
}

struct Case {
  BSplineCurve curve;
  Handle(Geom_BSplineCurve) occt;
  double size;
};

std::vector<Case> Cases() {
  std::vector<Case> out;
  Lcg g;
  for (int degree = 1; degree <= 7; ++degree) {
    for (int rep = 0; rep < 4; ++rep) {
      const bool rational = rep % 2 == 1;
      BSplineCurve c = RandomCurve(g, degree, degree + 4 + 3 * rep, rational);
      out.push_back({c, ToOcct(c), c.ControlBox().Diagonal()});
    }
  }
  return out;
}

TEST(OcctCrossCheck, PointsAndDerivatives) {
  Lcg g;
  g.s = 777;
  int checked = 0;
  for (const auto& cs : Cases()) {
    const auto box = TightBoundingBox(cs.curve).value();
    const double size = box.Diagonal();
    for (int k = 0; k < 200; ++k) {
      const double t = k == 0 ? 0.0 : k == 1 ? 1.0 : g.Next();
      gp_Pnt p;
      gp_Vec d1, d2;
      cs.occt->D2(t, p, d1, d2);
      const auto d = cs.curve.Derivatives(t, 2).value();
      EXPECT_LE(glm::length(d[0] - V(p)), 1e-12 * size) << cs.curve.Degree() << " t=" << t;
      EXPECT_LE(glm::length(d[1] - V(d1)), 1e-10 * glm::length(V(d1)) + 1e-13) << cs.curve.Degree();
      if (cs.curve.Degree() >= 2 || cs.curve.IsRational()) {
        EXPECT_LE(glm::length(d[2] - V(d2)), 1e-10 * glm::length(V(d2)) + 1e-12)
            << cs.curve.Degree();
      }
      ++checked;
    }
    // The batch path agrees too.
    std::vector<double> ts;
    for (int k = 0; k <= 1000; ++k) ts.push_back(k / 1000.0);
    std::vector<Vec3> pts(ts.size()), der(ts.size());
    ASSERT_TRUE(cs.curve.PointsD1(ts, pts, der).ok());
    for (size_t i = 0; i < ts.size(); ++i) {
      gp_Pnt p;
      gp_Vec d1;
      cs.occt->D1(ts[i], p, d1);
      EXPECT_LE(glm::length(pts[i] - V(p)), 1e-12 * size);
      EXPECT_LE(glm::length(der[i] - V(d1)), 1e-10 * glm::length(V(d1)) + 1e-13);
    }
  }
  EXPECT_EQ(checked, 28 * 200);
}

TEST(OcctCrossCheck, KnotInsertionMatchesOcct) {
  Lcg g;
  g.s = 999;
  for (const auto& cs : Cases()) {
    const int p = cs.curve.Degree();
    for (int rep = 0; rep < 3; ++rep) {
      const double u = 0.05 + 0.9 * g.Next();
      const int s = KnotMultiplicity(cs.curve.Knots(), u);
      const int times = std::max(1, std::min(p - s, 1 + rep));
      auto mine = InsertKnot(cs.curve, u, times);
      ASSERT_TRUE(mine.ok()) << mine.error().message();
      Handle(Geom_BSplineCurve) o = Handle(Geom_BSplineCurve)::DownCast(cs.occt->Copy());
      o->InsertKnot(u, times, 0.0, true);
      ExpectSamePoles(*mine, o, cs.size);
      for (int k = 0; k <= 100; ++k) {
        const double t = k / 100.0;
        EXPECT_LE(glm::length(mine->PointAt(t) - cs.curve.PointAt(t)), 1e-13 * cs.size);
      }
    }
  }
}

TEST(OcctCrossCheck, DegreeElevationMatchesOcct) {
  for (const auto& cs : Cases()) {
    for (int t = 1; t <= 2; ++t) {
      if (cs.curve.Degree() + t > 9) continue;
      auto mine = ElevateDegree(cs.curve, t);
      ASSERT_TRUE(mine.ok()) << mine.error().message();
      Handle(Geom_BSplineCurve) o = Handle(Geom_BSplineCurve)::DownCast(cs.occt->Copy());
      o->IncreaseDegree(cs.curve.Degree() + t);
      ExpectSamePoles(*mine, o, cs.size);
      for (int k = 0; k <= 100; ++k) {
        const double s = k / 100.0;
        EXPECT_LE(glm::length(mine->PointAt(s) - cs.curve.PointAt(s)), 1e-13 * cs.size)
            << cs.curve.Degree() << "+" << t;
      }
    }
  }
}

TEST(OcctCrossCheck, ArcLengthMatchesAbscissaPoint) {
  Lcg g;
  g.s = 4242;
  for (const auto& cs : Cases()) {
    GeomAdaptor_Curve adaptor(cs.occt);
    for (int rep = 0; rep < 3; ++rep) {
      double a = g.Next(), b = g.Next();
      if (rep == 0) {
        a = 0;
        b = 1;
      }
      if (a > b) std::swap(a, b);
      const double ref = GCPnts_AbscissaPoint::Length(adaptor, a, b, 1e-13);
      const auto mine = ArcLengthOf(cs.curve, a, b).value();
      EXPECT_NEAR(mine.length, ref, 1e-9 * ref)
          << cs.curve.Degree() << " [" << a << ", " << b << "]";
      EXPECT_LE(mine.errorBound, 1e-9 * ref);
    }
  }
}

TEST(OcctCrossCheck, ParameterAtLengthMatchesAbscissaPoint) {
  Lcg g;
  g.s = 1717;
  for (const auto& cs : Cases()) {
    GeomAdaptor_Curve adaptor(cs.occt);
    const double total = GCPnts_AbscissaPoint::Length(adaptor, 0.0, 1.0, 1e-13);
    for (int rep = 0; rep < 3; ++rep) {
      const double s = total * (0.05 + 0.9 * g.Next());
      GCPnts_AbscissaPoint ap(1e-13, adaptor, s, 0.0);
      ASSERT_TRUE(ap.IsDone());
      const double mine = ParameterAtLength(cs.curve, s).value();
      // Compare where the two parameters land by arc length (robust where the speed is tiny).
      const double lm = GCPnts_AbscissaPoint::Length(adaptor, 0.0, mine, 1e-13);
      EXPECT_NEAR(lm, s, 1e-9 * total) << cs.curve.Degree();
      const double speed = glm::length(cs.curve.Derivatives(mine, 1).value()[1]);
      EXPECT_NEAR(mine, ap.Parameter(), 1e-9 * total / std::max(speed, 1e-3)) << cs.curve.Degree();
    }
  }
}

TEST(OcctCrossCheck, ClosestPointIsNeverWorseThanOcct) {
  Lcg g;
  g.s = 31337;
  for (const auto& cs : Cases()) {
    for (int rep = 0; rep < 10; ++rep) {
      const Vec3 q(2 * g.Next() - 1, 2 * g.Next() - 1, 2 * g.Next() - 1);
      GeomAPI_ProjectPointOnCurve proj(gp_Pnt(q.x, q.y, q.z), cs.occt);
      const auto mine = ClosestPointOn(cs.curve, q).value();
      // OCCT only reports interior extrema; the end points are candidates too.
      double ref =
          std::min(glm::length(cs.curve.PointAt(0) - q), glm::length(cs.curve.PointAt(1) - q));
      if (proj.NbPoints() > 0) ref = std::min(ref, proj.LowerDistance());
      EXPECT_LE(mine.distance, ref + 1e-12 * cs.size)
          << "degree " << cs.curve.Degree() << " occt t "
          << (proj.NbPoints() > 0 ? proj.LowerDistanceParameter() : -1.0) << " mine t " << mine.t
          << " coons distance at occt t "
          << (proj.NbPoints() > 0 ? glm::length(cs.curve.PointAt(proj.LowerDistanceParameter()) - q)
                                  : -1.0);
      EXPECT_NEAR(glm::length(cs.curve.PointAt(mine.t) - q), mine.distance,
                  1e-15 + 1e-15 * mine.distance);
    }
  }
}

TEST(OcctCrossCheck, KnotRemovalAfterInsertionMatchesOcct) {
  Lcg g;
  g.s = 5150;
  for (const auto& cs : Cases()) {
    if (cs.curve.Degree() < 2) continue;
    const double u = 0.1 + 0.8 * g.Next();
    auto inserted = InsertKnot(cs.curve, u, 1).value();
    auto removal = RemoveKnot(inserted, u, 1, 1e-9).value();
    EXPECT_EQ(removal.removed, 1);
    Handle(Geom_BSplineCurve) o = ToOcct(inserted);
    int index = 0;
    for (int i = 1; i <= o->NbKnots(); ++i)
      if (o->Knot(i) == u) index = i;
    ASSERT_GT(index, 0);
    ASSERT_TRUE(o->RemoveKnot(index, 0, 1e-9));
    ExpectSamePoles(removal.curve, o, cs.size);
    // A knot of the original random curve is essential: neither library removes it.
    const auto breaks =
        InteriorBreakpoints(cs.curve.Degree(), cs.curve.Knots(), cs.curve.NumControlPoints());
    if (breaks.empty()) continue;
    const double k = breaks[0];
    const int mult = KnotMultiplicity(cs.curve.Knots(), k);
    auto keep = RemoveKnot(cs.curve, k, 1, 1e-9).value();
    Handle(Geom_BSplineCurve) o2 = ToOcct(cs.curve);
    int idx2 = 0;
    for (int i = 1; i <= o2->NbKnots(); ++i)
      if (o2->Knot(i) == k) idx2 = i;
    EXPECT_EQ(keep.removed == 1, o2->RemoveKnot(idx2, mult - 1, 1e-9));
  }
}

TEST(OcctCrossCheck, SplitMatchesOcctSegment) {
  Lcg g;
  g.s = 8080;
  for (const auto& cs : Cases()) {
    const double t = 0.1 + 0.8 * g.Next();
    auto halves = Split(cs.curve, t).value();
    Handle(Geom_BSplineCurve) left = Handle(Geom_BSplineCurve)::DownCast(cs.occt->Copy());
    Handle(Geom_BSplineCurve) right = Handle(Geom_BSplineCurve)::DownCast(cs.occt->Copy());
    left->Segment(0.0, t);
    right->Segment(t, 1.0);
    ExpectSamePoles(halves.first, left, cs.size);
    ExpectSamePoles(halves.second, right, cs.size);
  }
}

TEST(OcctCrossCheck, PeriodicCurvesMatchOcctPeriodic) {
  Lcg g;
  g.s = 6060;
  for (int degree = 1; degree <= 7; ++degree) {
    const int n = degree + 3;
    std::vector<Vec3> pts(n);
    std::vector<double> w(n);
    for (int i = 0; i < n; ++i) {
      pts[i] = Vec3(2 * g.Next() - 1, 2 * g.Next() - 1, 2 * g.Next() - 1);
      w[i] = 0.2 + 4.8 * g.Next();
    }
    auto c = BSplineCurve::CreatePeriodic(degree, pts, w).value();
    // OCCT periodic form: n poles, n+1 distinct uniform knots of multiplicity 1 on [0, n].
    TColgp_Array1OfPnt poles(1, n);
    TColStd_Array1OfReal weights(1, n), knots(1, n + 1);
    TColStd_Array1OfInteger mults(1, n + 1);
    for (int i = 0; i < n; ++i) {
      // The pole numbering of the two periodic forms may differ by a rotation; the parameter
      // shift found below aligns them.
      poles(i + 1) = gp_Pnt(pts[i].x, pts[i].y, pts[i].z);
      weights(i + 1) = w[i];
    }
    for (int i = 0; i <= n; ++i) {
      knots(i + 1) = i;
      mults(i + 1) = 1;
    }
    Handle(Geom_BSplineCurve) o = new Geom_BSplineCurve(poles, weights, knots, mults, degree, true);
    const double size = c.ControlBox().Diagonal();
    // Find the integer shift between the two parametrizations on the first sample, then check
    // every sample with it.
    int shift = -1;
    for (int s = 0; s < n && shift < 0; ++s) {
      gp_Pnt p;
      o->D0(0.37 + s, p);
      if (glm::length(c.PointAt(0.37) - V(p)) < 1e-10 * size) shift = s;
    }
    ASSERT_GE(shift, 0) << "degree " << degree;
    for (int k = 0; k <= 100; ++k) {
      const double t = n * k / 100.0;
      gp_Pnt p;
      gp_Vec d1;
      o->D1(std::fmod(t + shift, double(n)), p, d1);
      const auto d = c.Derivatives(t, 1).value();
      EXPECT_LE(glm::length(d[0] - V(p)), 1e-12 * size) << degree;
      // A degree-1 curve has corners at the knots: one-sided derivatives may differ there.
      if (degree > 1 || t != std::floor(t)) {
        EXPECT_LE(glm::length(d[1] - V(d1)), 1e-10 * glm::length(V(d1)) + 1e-13) << degree;
      }
    }
  }
}

TEST(OcctCrossCheck, SurfacePointsAndPartials) {
  Lcg g;
  g.s = 2024;
  for (int p = 1; p <= 5; ++p) {
    for (bool rational : {false, true}) {
      const int nu = p + 4, nv = p + 3, q = std::max(1, p - 1);
      std::vector<Vec3> pts;
      std::vector<double> w;
      for (int i = 0; i < nu * nv; ++i) {
        pts.push_back(Vec3(2 * g.Next() - 1, 2 * g.Next() - 1, 2 * g.Next() - 1));
        w.push_back(rational ? 0.2 + 4.8 * g.Next() : 1.0);
      }
      auto ku = ClampedUniformKnots(p, nu), kv = ClampedUniformKnots(q, nv);
      auto s = surfaces::BSplineSurface::Create(p, q, ku, kv, nu, nv, pts,
                                                rational ? w : std::vector<double>{})
                   .value();
      TColgp_Array2OfPnt poles(1, nu, 1, nv);
      TColStd_Array2OfReal weights(1, nu, 1, nv);
      for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
          const Vec3& c = pts[i * nv + j];
          poles(i + 1, j + 1) = gp_Pnt(c.x, c.y, c.z);
          weights(i + 1, j + 1) = w[i * nv + j];
        }
      TColStd_Array1OfReal kU(1, 1), kV(1, 1);
      TColStd_Array1OfInteger mU(1, 1), mV(1, 1);
      Flatten(ku, kU, mU);
      Flatten(kv, kV, mV);
      Handle(Geom_BSplineSurface) o =
          rational ? new Geom_BSplineSurface(poles, weights, kU, kV, mU, mV, p, q)
                   : new Geom_BSplineSurface(poles, kU, kV, mU, mV, p, q);
      const double size = s.ControlBox().Diagonal();
      std::vector<double> us, vs;
      for (int k = 0; k <= 40; ++k) us.push_back(k / 40.0);
      for (int k = 0; k <= 30; ++k) vs.push_back(k / 30.0);
      std::vector<surfaces::SurfacePoint> grid(us.size() * vs.size());
      ASSERT_TRUE(s.EvaluateGridD1(us, vs, grid).ok());
      for (size_t a = 0; a < us.size(); ++a)
        for (size_t b = 0; b < vs.size(); ++b) {
          gp_Pnt P;
          gp_Vec Du, Dv;
          o->D1(us[a], vs[b], P, Du, Dv);
          const auto& m = grid[a * vs.size() + b];
          EXPECT_LE(glm::length(m.point - V(P)), 1e-12 * size);
          EXPECT_LE(glm::length(m.du - V(Du)), 1e-10 * glm::length(V(Du)) + 1e-12);
          EXPECT_LE(glm::length(m.dv - V(Dv)), 1e-10 * glm::length(V(Dv)) + 1e-12);
          if ((a + b) % 7 != 0) continue;
          // Second partials through the general (A4.4) path.
          gp_Vec Duu, Dvv, Duv;
          o->D2(us[a], vs[b], P, Du, Dv, Duu, Dvv, Duv);
          const auto d = s.Derivatives(us[a], vs[b], 2).value();
          EXPECT_LE(glm::length(d[2 * 3 + 0] - V(Duu)), 1e-10 * glm::length(V(Duu)) + 1e-11);
          EXPECT_LE(glm::length(d[0 * 3 + 2] - V(Dvv)), 1e-10 * glm::length(V(Dvv)) + 1e-11);
          EXPECT_LE(glm::length(d[1 * 3 + 1] - V(Duv)), 1e-10 * glm::length(V(Duv)) + 1e-11);
        }
    }
  }
}

}  // namespace
}  // namespace coons::curves
