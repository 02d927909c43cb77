// Spline evaluation speed: Coons against OCCT (Geom_*::D0/D1 and the cached GeomAdaptor_*
// path) and SISL (s1227/s1421), on the cases of ../shared/peers/splines.md, in one process on
// one thread. Coons runs every path it has: batch (Points/PointsD1, EvaluateGrid/GridD1) and
// one call per point (PointAt, CurveEvaluator, Point/PointD1). Each (case, implementation) does one
// warm-up and 5 timed runs; the table shows the median, the rate in millions of points per second
// and the checksum against the reference.
//
// Usage: bench_splines [--runs N] [--only SUBSTRING]

#include <GeomAdaptor_Curve.hxx>
#include <GeomAdaptor_Surface.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_BezierSurface.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "coons/curves/bspline_curve.h"
#include "coons/curves/curve_evaluator.h"
#include "coons/surfaces/bezier_surface.h"
#include "coons/surfaces/bspline_surface.h"

extern "C" {
#include <sisl.h>
}

namespace {

using coons::kernel::Vec3;

struct Lcg {
  uint32_t s = 12345;
  double Next() {
    s = 1664525u * s + 1013904223u;
    return s / 4294967296.0;
  }
};

constexpr int kCurvePoints = 1000000;
constexpr int kGrid = 1000;

struct Inputs {
  std::vector<Vec3> curvePts;      // 60
  std::vector<double> weights;     // 60
  std::vector<double> curveKnots;  // 64
  std::vector<Vec3> surfPts;       // 20 x 20, u outer
  std::vector<double> surfKnots;   // 24
  std::vector<Vec3> patch;         // 4 x 4, u outer
  std::vector<double> ts;          // 1e6
  std::vector<double> grid;        // 1000
};

Inputs MakeInputs() {
  Inputs in;
  Lcg g;
  for (int i = 0; i < 60; ++i) {
    const double x = 2 * g.Next() - 1, y = 2 * g.Next() - 1, z = 2 * g.Next() - 1;
    in.curvePts.push_back(Vec3(x, y, z));
  }
  for (int i = 0; i < 60; ++i) in.weights.push_back(0.2 + 4.8 * g.Next());
  in.curveKnots = {0, 0, 0, 0};
  for (int k = 1; k < 57; ++k) in.curveKnots.push_back(k / 57.0);
  in.curveKnots.insert(in.curveKnots.end(), 4, 1.0);
  Lcg h;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
      in.surfPts.push_back(Vec3(-1 + 2 * i / 19.0, -1 + 2 * j / 19.0, 2 * h.Next() - 1));
  in.surfKnots = {0, 0, 0, 0};
  for (int k = 1; k < 17; ++k) in.surfKnots.push_back(k / 17.0);
  in.surfKnots.insert(in.surfKnots.end(), 4, 1.0);
  std::ifstream f(std::string(COONS_SHARED_DIR) + "/data/teapot/teapot28.bpt");
  int count = 0, du = 0, dv = 0;
  if (f >> count >> du >> dv && du == 3 && dv == 3) {
    for (int k = 0; k < 16; ++k) {
      Vec3 p;
      f >> p.x >> p.y >> p.z;
      in.patch.push_back(p);
    }
  }
  for (int i = 0; i < kCurvePoints; ++i) in.ts.push_back(i / 999999.0);
  for (int a = 0; a < kGrid; ++a) in.grid.push_back(a / 999.0);
  return in;
}

struct Row {
  std::string caseName, impl;
  double ms = 0, mpts = 0, checksum = 0, reference = 0;
};

std::vector<Row> rows;
int runs = 5;
std::string only;

void Measure(const std::string& caseName, const std::string& impl, double reference,
             const std::function<double()>& body) {
  if (!only.empty() && (caseName + " " + impl).find(only) == std::string::npos) return;
  double checksum = body();  // warm-up
  std::vector<double> times;
  for (int r = 0; r < runs; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    checksum = body();
    const auto t1 = std::chrono::steady_clock::now();
    times.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  std::sort(times.begin(), times.end());
  const double med = times[times.size() / 2];
  rows.push_back({caseName, impl, med, 1e6 / (med * 1e3), checksum, reference});
  std::fprintf(stderr, "%-22s %-26s %9.2f ms %8.1f Mpts/s  checksum %.15g (ref %.15g)\n",
               caseName.c_str(), impl.c_str(), med, 1e6 / (med * 1e3), checksum, reference);
}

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

inline double Sum(const gp_Pnt& p) { return p.X() + p.Y() + p.Z(); }
inline double Sum(const gp_Vec& p) { return p.X() + p.Y() + p.Z(); }
inline double Sum(const Vec3& p) { return p.x + p.y + p.z; }

void CurveCases(const Inputs& in, bool rational) {
  const std::string name = rational ? "nurbs_curve" : "bspline_curve";
  const double ref0 = rational ? 105097.7988928 : 114550.278413818;
  const double ref1 = rational ? 1442713.04811526 : 1442703.222001;
  auto curve = coons::curves::BSplineCurve::Create(3, in.curveKnots, in.curvePts,
                                                   rational ? in.weights : std::vector<double>{})
                   .value();
  std::vector<Vec3> out(kCurvePoints), der(kCurvePoints);
  Measure(name + " D0", "Coons batch (Points)", ref0, [&] {
    if (!curve.Points(in.ts, out).ok()) return std::nan("");
    double s = 0;
    for (const auto& p : out) s += Sum(p);
    return s;
  });
  Measure(name + " D0", "Coons pointwise (PointAt)", ref0, [&] {
    double s = 0;
    for (int i = 0; i < kCurvePoints; ++i) s += Sum(curve.PointAt(i / 999999.0));
    return s;
  });
  Measure(name + " D0", "Coons pointwise (CurveEvaluator)", ref0, [&] {
    coons::curves::CurveEvaluator ev(curve);
    double s = 0;
    for (int i = 0; i < kCurvePoints; ++i) s += Sum(ev.PointAt(i / 999999.0));
    return s;
  });
  Measure(name + " D1", "Coons batch (PointsD1)", ref1, [&] {
    if (!curve.PointsD1(in.ts, out, der).ok()) return std::nan("");
    double s = 0;
    for (const auto& d : der) s += Sum(d);
    return s;
  });

  TColgp_Array1OfPnt poles(1, 60);
  TColStd_Array1OfReal w(1, 60);
  for (int i = 0; i < 60; ++i) {
    poles(i + 1) = gp_Pnt(in.curvePts[i].x, in.curvePts[i].y, in.curvePts[i].z);
    w(i + 1) = in.weights[i];
  }
  TColStd_Array1OfReal knots(1, 1);
  TColStd_Array1OfInteger mults(1, 1);
  Flatten(in.curveKnots, knots, mults);
  Handle(Geom_BSplineCurve) occ = rational ? new Geom_BSplineCurve(poles, w, knots, mults, 3)
                                           : new Geom_BSplineCurve(poles, knots, mults, 3);
  Measure(name + " D0", "OCCT Geom D0", ref0, [&] {
    double s = 0;
    gp_Pnt p;
    for (int i = 0; i < kCurvePoints; ++i) {
      occ->D0(i / 999999.0, p);
      s += Sum(p);
    }
    return s;
  });
  Measure(name + " D0", "OCCT GeomAdaptor D0", ref0, [&] {
    GeomAdaptor_Curve ad(occ);
    double s = 0;
    gp_Pnt p;
    for (int i = 0; i < kCurvePoints; ++i) {
      ad.D0(i / 999999.0, p);
      s += Sum(p);
    }
    return s;
  });
  Measure(name + " D1", "OCCT Geom D1", ref1, [&] {
    double s = 0;
    gp_Pnt p;
    gp_Vec v;
    for (int i = 0; i < kCurvePoints; ++i) {
      occ->D1(i / 999999.0, p, v);
      s += Sum(v);
    }
    return s;
  });
  Measure(name + " D1", "OCCT GeomAdaptor D1", ref1, [&] {
    GeomAdaptor_Curve ad(occ);
    double s = 0;
    gp_Pnt p;
    gp_Vec v;
    for (int i = 0; i < kCurvePoints; ++i) {
      ad.D1(i / 999999.0, p, v);
      s += Sum(v);
    }
    return s;
  });

  // SISL: kind 1 polynomial (3 coordinates), kind 2 rational (homogeneous w*P, w).
  std::vector<double> coef;
  for (int i = 0; i < 60; ++i) {
    const double wi = rational ? in.weights[i] : 1.0;
    coef.push_back(in.curvePts[i].x * wi);
    coef.push_back(in.curvePts[i].y * wi);
    coef.push_back(in.curvePts[i].z * wi);
    if (rational) coef.push_back(wi);
  }
  std::vector<double> kn = in.curveKnots;
  SISLCurve* sc = newCurve(60, 4, kn.data(), coef.data(), rational ? 2 : 1, 3, 1);
  for (int der = 0; der <= 1; ++der) {
    Measure(name + (der ? " D1" : " D0"), der ? "SISL s1227 D1" : "SISL s1227 D0",
            der ? ref1 : ref0, [&] {
              double s = 0, d[6];
              int left = 0, stat = 0;
              for (int i = 0; i < kCurvePoints; ++i) {
                s1227(sc, der, i / 999999.0, &left, d, &stat);
                s += der ? d[3] + d[4] + d[5] : d[0] + d[1] + d[2];
              }
              return s;
            });
  }
  freeCurve(sc);
}

void SurfaceCases(const Inputs& in) {
  const double ref0 = 20882.1951865276, ref1 = 3673563.46031171;
  auto surf =
      coons::surfaces::BSplineSurface::Create(3, 3, in.surfKnots, in.surfKnots, 20, 20, in.surfPts)
          .value();
  std::vector<Vec3> out(kGrid * kGrid);
  std::vector<coons::surfaces::SurfacePoint> out1(kGrid * kGrid);
  Measure("bspline_surface D0", "Coons grid (EvaluateGrid)", ref0, [&] {
    if (!surf.EvaluateGrid(in.grid, in.grid, out).ok()) return std::nan("");
    double s = 0;
    for (const auto& p : out) s += Sum(p);
    return s;
  });
  Measure("bspline_surface D0", "Coons pointwise (Point)", ref0, [&] {
    double s = 0;
    for (int a = 0; a < kGrid; ++a)
      for (int b = 0; b < kGrid; ++b) s += Sum(surf.Point(a / 999.0, b / 999.0).value());
    return s;
  });
  Measure("bspline_surface D1", "Coons pointwise (PointD1)", ref1, [&] {
    double s = 0;
    for (int a = 0; a < kGrid; ++a)
      for (int b = 0; b < kGrid; ++b) {
        const auto d = surf.PointD1(a / 999.0, b / 999.0).value();
        s += Sum(d.du) + Sum(d.dv);
      }
    return s;
  });
  Measure("bspline_surface D1", "Coons grid (EvaluateGridD1)", ref1, [&] {
    if (!surf.EvaluateGridD1(in.grid, in.grid, out1).ok()) return std::nan("");
    double s = 0;
    for (const auto& p : out1) s += Sum(p.du) + Sum(p.dv);
    return s;
  });
  TColgp_Array2OfPnt poles(1, 20, 1, 20);
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) {
      const Vec3& p = in.surfPts[i * 20 + j];
      poles(i + 1, j + 1) = gp_Pnt(p.x, p.y, p.z);
    }
  TColStd_Array1OfReal knots(1, 1);
  TColStd_Array1OfInteger mults(1, 1);
  Flatten(in.surfKnots, knots, mults);
  Handle(Geom_BSplineSurface) occ =
      new Geom_BSplineSurface(poles, knots, knots, mults, mults, 3, 3);
  Measure("bspline_surface D0", "OCCT Geom D0", ref0, [&] {
    double s = 0;
    gp_Pnt p;
    for (int a = 0; a < kGrid; ++a)
      for (int b = 0; b < kGrid; ++b) {
        occ->D0(a / 999.0, b / 999.0, p);
        s += Sum(p);
      }
    return s;
  });
  Measure("bspline_surface D0", "OCCT GeomAdaptor D0", ref0, [&] {
    GeomAdaptor_Surface ad(occ);
    double s = 0;
    gp_Pnt p;
    for (int a = 0; a < kGrid; ++a)
      for (int b = 0; b < kGrid; ++b) {
        ad.D0(a / 999.0, b / 999.0, p);
        s += Sum(p);
      }
    return s;
  });
  Measure("bspline_surface D1", "OCCT Geom D1", ref1, [&] {
    double s = 0;
    gp_Pnt p;
    gp_Vec du, dv;
    for (int a = 0; a < kGrid; ++a)
      for (int b = 0; b < kGrid; ++b) {
        occ->D1(a / 999.0, b / 999.0, p, du, dv);
        s += Sum(du) + Sum(dv);
      }
    return s;
  });
  Measure("bspline_surface D1", "OCCT GeomAdaptor D1", ref1, [&] {
    GeomAdaptor_Surface ad(occ);
    double s = 0;
    gp_Pnt p;
    gp_Vec du, dv;
    for (int a = 0; a < kGrid; ++a)
      for (int b = 0; b < kGrid; ++b) {
        ad.D1(a / 999.0, b / 999.0, p, du, dv);
        s += Sum(du) + Sum(dv);
      }
    return s;
  });
  // SISL stores vertices with the first parameter direction running fastest.
  std::vector<double> coef;
  for (int j = 0; j < 20; ++j)
    for (int i = 0; i < 20; ++i) {
      const Vec3& p = in.surfPts[i * 20 + j];
      coef.insert(coef.end(), {p.x, p.y, p.z});
    }
  std::vector<double> k1 = in.surfKnots, k2 = in.surfKnots;
  SISLSurf* ss = newSurf(20, 20, 4, 4, k1.data(), k2.data(), coef.data(), 1, 3, 1);
  for (int der = 0; der <= 1; ++der) {
    Measure(std::string("bspline_surface ") + (der ? "D1" : "D0"),
            der ? "SISL s1421 D1" : "SISL s1421 D0", der ? ref1 : ref0, [&] {
              double s = 0, d[9], nrm[3], par[2];
              int l1 = 0, l2 = 0, stat = 0;
              for (int a = 0; a < kGrid; ++a)
                for (int b = 0; b < kGrid; ++b) {
                  par[0] = a / 999.0;
                  par[1] = b / 999.0;
                  s1421(ss, der, par, &l1, &l2, d, nrm, &stat);
                  s += der ? d[3] + d[4] + d[5] + d[6] + d[7] + d[8] : d[0] + d[1] + d[2];
                }
              return s;
            });
  }
  freeSurf(ss);
}

void PatchCases(const Inputs& in) {
  if (in.patch.size() != 16) {
    std::fprintf(stderr, "teapot28.bpt not found: Bezier patch case skipped\n");
    return;
  }
  const double ref0 = 656896.364364394;
  auto patch = coons::surfaces::BezierSurface::Create(3, 3, in.patch).value();
  std::vector<Vec3> out(kGrid * kGrid);
  Measure("bezier_patch D0", "Coons grid (EvaluateGrid)", ref0, [&] {
    if (!patch.EvaluateGrid(in.grid, in.grid, out).ok()) return std::nan("");
    double s = 0;
    for (const auto& p : out) s += Sum(p);
    return s;
  });
  Measure("bezier_patch D0", "Coons pointwise (Point)", ref0, [&] {
    double s = 0;
    for (int a = 0; a < kGrid; ++a)
      for (int b = 0; b < kGrid; ++b) s += Sum(patch.Point(a / 999.0, b / 999.0).value());
    return s;
  });
  const double ref1 = -804853.321982158;
  std::vector<coons::surfaces::SurfacePoint> out1(kGrid * kGrid);
  Measure("bezier_patch D1", "Coons grid (EvaluateGridD1)", ref1, [&] {
    if (!patch.EvaluateGridD1(in.grid, in.grid, out1).ok()) return std::nan("");
    double s = 0;
    for (const auto& p : out1) s += Sum(p.du) + Sum(p.dv);
    return s;
  });
  Measure("bezier_patch D1", "Coons pointwise (PointD1)", ref1, [&] {
    double s = 0;
    for (int a = 0; a < kGrid; ++a)
      for (int b = 0; b < kGrid; ++b) {
        const auto d = patch.PointD1(a / 999.0, b / 999.0).value();
        s += Sum(d.du) + Sum(d.dv);
      }
    return s;
  });
  TColgp_Array2OfPnt poles(1, 4, 1, 4);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const Vec3& p = in.patch[i * 4 + j];
      poles(i + 1, j + 1) = gp_Pnt(p.x, p.y, p.z);
    }
  Handle(Geom_BezierSurface) occ = new Geom_BezierSurface(poles);
  Measure("bezier_patch D0", "OCCT Geom D0", ref0, [&] {
    double s = 0;
    gp_Pnt p;
    for (int a = 0; a < kGrid; ++a)
      for (int b = 0; b < kGrid; ++b) {
        occ->D0(a / 999.0, b / 999.0, p);
        s += Sum(p);
      }
    return s;
  });
  Measure("bezier_patch D0", "OCCT GeomAdaptor D0", ref0, [&] {
    GeomAdaptor_Surface ad(occ);
    double s = 0;
    gp_Pnt p;
    for (int a = 0; a < kGrid; ++a)
      for (int b = 0; b < kGrid; ++b) {
        ad.D0(a / 999.0, b / 999.0, p);
        s += Sum(p);
      }
    return s;
  });
  Measure("bezier_patch D1", "OCCT Geom D1", ref1, [&] {
    double s = 0;
    gp_Pnt p;
    gp_Vec du, dv;
    for (int a = 0; a < kGrid; ++a)
      for (int b = 0; b < kGrid; ++b) {
        occ->D1(a / 999.0, b / 999.0, p, du, dv);
        s += Sum(du) + Sum(dv);
      }
    return s;
  });
  Measure("bezier_patch D1", "OCCT GeomAdaptor D1", ref1, [&] {
    GeomAdaptor_Surface ad(occ);
    double s = 0;
    gp_Pnt p;
    gp_Vec du, dv;
    for (int a = 0; a < kGrid; ++a)
      for (int b = 0; b < kGrid; ++b) {
        ad.D1(a / 999.0, b / 999.0, p, du, dv);
        s += Sum(du) + Sum(dv);
      }
    return s;
  });
  std::vector<double> coef;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const Vec3& p = in.patch[i * 4 + j];
      coef.insert(coef.end(), {p.x, p.y, p.z});
    }
  std::vector<double> k1{0, 0, 0, 0, 1, 1, 1, 1}, k2 = k1;
  SISLSurf* ss = newSurf(4, 4, 4, 4, k1.data(), k2.data(), coef.data(), 1, 3, 1);
  for (int der = 0; der <= 1; ++der) {
    Measure(std::string("bezier_patch ") + (der ? "D1" : "D0"),
            der ? "SISL s1421 D1" : "SISL s1421 D0", der ? ref1 : ref0, [&] {
              double s = 0, d[9], nrm[3], par[2];
              int l1 = 0, l2 = 0, stat = 0;
              for (int a = 0; a < kGrid; ++a)
                for (int b = 0; b < kGrid; ++b) {
                  par[0] = a / 999.0;
                  par[1] = b / 999.0;
                  s1421(ss, der, par, &l1, &l2, d, nrm, &stat);
                  s += der ? d[3] + d[4] + d[5] + d[6] + d[7] + d[8] : d[0] + d[1] + d[2];
                }
              return s;
            });
  }
  freeSurf(ss);
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--runs") && i + 1 < argc)
      runs = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--only") && i + 1 < argc)
      only = argv[++i];
  }
  const Inputs in = MakeInputs();
  CurveCases(in, false);
  CurveCases(in, true);
  SurfaceCases(in);
  PatchCases(in);
  // Markdown table with the ratio to the best peer of each case.
  std::printf("| case | implementation | median ms | M points/s | vs best peer | checksum ok |\n");
  std::printf("|---|---|---:|---:|---:|:---:|\n");
  for (const auto& r : rows) {
    double bestPeer = 0;
    for (const auto& o : rows)
      if (o.caseName == r.caseName && o.impl.rfind("Coons", 0) != 0)
        bestPeer = std::max(bestPeer, o.mpts);
    const bool ok = std::abs(r.checksum - r.reference) <= 1e-9 * std::abs(r.reference);
    std::printf("| %s | %s | %.2f | %.1f | %.2fx | %s (%.15g) |\n", r.caseName.c_str(),
                r.impl.c_str(), r.ms, r.mpts, bestPeer > 0 ? r.mpts / bestPeer : 0.0,
                ok ? "yes" : "NO", r.checksum);
  }
  return 0;
}
