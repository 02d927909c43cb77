#include "coons/curves/bspline_ops.h"

#include <algorithm>
#include <cmath>

#include "format.h"

namespace coons::curves {

using detail::FormatNumber;
using detail::Invalid;

namespace {

struct Homog {
  int p = 0;
  std::vector<double> U;
  std::vector<Vec4> Pw;
  bool rational = false;
};

Homog ToHomog(const BSplineCurve& c) {
  return {c.Degree(), c.Knots(), c.HomogeneousControlPoints(), c.IsRational()};
}

BSplineCurve FromHomog(const Homog& h) {
  // The operations are exact transformations of a valid curve: the result is valid too.
  return BSplineCurve::FromHomogeneous(h.p, h.U, h.Pw, h.rational).value();
}

// A5.1: insert u r times, k the span with U[k] <= u < U[k+1], s the multiplicity of u.
void InsertRaw(Homog& h, double u, int k, int s, int r) {
  if (r <= 0) return;
  const int p = h.p, np = static_cast<int>(h.Pw.size()) - 1, mp = np + p + 1;
  const auto& UP = h.U;
  const auto& Pw = h.Pw;
  std::vector<double> UQ(mp + r + 1);
  std::vector<Vec4> Qw(np + r + 1), Rw(p + 1);
  for (int i = 0; i <= k; ++i) UQ[i] = UP[i];
  for (int i = 1; i <= r; ++i) UQ[k + i] = u;
  for (int i = k + 1; i <= mp; ++i) UQ[i + r] = UP[i];
  for (int i = 0; i <= k - p; ++i) Qw[i] = Pw[i];
  for (int i = k - s; i <= np; ++i) Qw[i + r] = Pw[i];
  for (int i = 0; i <= p - s; ++i) Rw[i] = Pw[k - p + i];
  int L = 0;
  for (int j = 1; j <= r; ++j) {
    L = k - p + j;
    for (int i = 0; i <= p - j - s; ++i) {
      const double alpha = (u - UP[L + i]) / (UP[i + k + 1] - UP[L + i]);
      Rw[i] = alpha * Rw[i + 1] + (1.0 - alpha) * Rw[i];
    }
    Qw[L] = Rw[0];
    Qw[k + r - j - s] = Rw[p - j - s];
  }
  for (int i = L + 1; i < k - s; ++i) Qw[i] = Rw[i - L];
  h.U = std::move(UQ);
  h.Pw = std::move(Qw);
}

int Mult(const std::vector<double>& U, double u) {
  return static_cast<int>(std::count(U.begin(), U.end(), u));
}

// Span k with U[k] <= u < U[k+1] (u may equal the domain end if a larger knot follows).
int SpanRight(const std::vector<double>& U, double u) {
  return static_cast<int>(std::upper_bound(U.begin(), U.end(), u) - U.begin()) - 1;
}

void ClampRaw(Homog& h) {
  const int p = h.p;
  int n = static_cast<int>(h.Pw.size());
  const double a = h.U[p], b = h.U[n];
  // Start: raise the multiplicity of a to p, then drop the knots and points before it.
  int sa = Mult(h.U, a);
  if (h.U[0] != a || sa < p + 1) {
    const int k = SpanRight(h.U, a);
    InsertRaw(h, a, k, sa, std::max(0, p - sa));
    const int first = static_cast<int>(std::lower_bound(h.U.begin(), h.U.end(), a) - h.U.begin());
    // Now a occupies [first, first+p-1]; keep one more copy in front.
    const int drop = first - 1;
    if (drop > 0) {
      h.U.erase(h.U.begin(), h.U.begin() + drop);
      h.Pw.erase(h.Pw.begin(), h.Pw.begin() + drop);
    } else if (drop < 0) {
      h.U.insert(h.U.begin(), a);
    }
    h.U[0] = a;
  }
  n = static_cast<int>(h.Pw.size());
  int sb = Mult(h.U, b);
  if (h.U.back() != b || sb < p + 1) {
    if (h.U.back() != b) {
      const int k = SpanRight(h.U, b);
      InsertRaw(h, b, k, sb, std::max(0, p - sb));
    }
    const int last = static_cast<int>(std::upper_bound(h.U.begin(), h.U.end(), b) - h.U.begin());
    // b occupies [last-p, last-1]; keep one copy after, drop the rest.
    const int keep = last + 1;
    h.U.resize(keep);
    h.U[keep - 1] = b;
    h.Pw.resize(keep - p - 1);
  }
  (void)n;
}

bool IsClamped(const BSplineCurve& c) {
  const auto& U = c.Knots();
  const int p = c.Degree();
  return U[0] == U[p] && U[U.size() - 1] == U[U.size() - 1 - p];
}

double Binom(int n, int k) {
  double r = 1.0;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

}  // namespace

Result<BSplineCurve> InsertKnot(const BSplineCurve& curve, double u, int times) {
  const Interval d = curve.Domain();
  if (!std::isfinite(u) || !(u > d.t0 && u < d.t1))
    return Invalid("knot " + FormatNumber(u) + " not strictly inside the domain [" +
                   FormatNumber(d.t0) + ", " + FormatNumber(d.t1) + "]");
  if (times < 0) return Invalid("insertion count (" + std::to_string(times) + ") < 0");
  const int s = KnotMultiplicity(curve.Knots(), u);
  if (s + times > curve.Degree()) {
    return Invalid("cannot insert knot " + FormatNumber(u) + " " + std::to_string(times) +
                   " times: multiplicity " + std::to_string(s) + " + " + std::to_string(times) +
                   " > degree " + std::to_string(curve.Degree()));
  }
  if (times == 0) return curve;
  Homog h = ToHomog(curve);
  InsertRaw(h, u, SpanRight(h.U, u), s, times);
  return FromHomog(h);
}

Result<BSplineCurve> RefineKnots(const BSplineCurve& curve, const std::vector<double>& newKnots) {
  std::vector<double> x = newKnots;
  for (double v : x)
    if (!std::isfinite(v)) return Invalid("knot to insert is " + FormatNumber(v));
  std::sort(x.begin(), x.end());
  BSplineCurve c = curve;
  for (double v : x) {
    COONS_ASSIGN_OR_RETURN(c, InsertKnot(c, v, 1));
  }
  return c;
}

Result<KnotRemoval> RemoveKnot(const BSplineCurve& curve, double u, int times, double tolerance) {
  if (!std::isfinite(tolerance) || tolerance < 0)
    return Invalid("tolerance (" + FormatNumber(tolerance) + ") is not >= 0");
  if (times < 1) return Invalid("removal count (" + std::to_string(times) + ") < 1");
  const Interval d = curve.Domain();
  const int s = KnotMultiplicity(curve.Knots(), u);
  if (!(u > d.t0 && u < d.t1) || s == 0)
    return Invalid("knot " + FormatNumber(u) + " is not an interior knot of the curve");
  const int p = curve.Degree();
  std::vector<double> U = curve.Knots();
  std::vector<Vec4> Pw = curve.HomogeneousControlPoints();
  const int n = static_cast<int>(Pw.size()) - 1;
  const int m = n + p + 1;
  const int r = static_cast<int>(std::upper_bound(U.begin(), U.end(), u) - U.begin()) - 1;
  // Homogeneous tolerance from a distance tolerance (NURBS Book eq. 5.30).
  double wmin = INFINITY, pmax = 0;
  for (const auto& q : Pw) {
    wmin = std::min(wmin, q.w);
    pmax = std::max(pmax, glm::length(Vec3(q) / q.w));
  }
  const double tol = tolerance * wmin / (1.0 + pmax);
  const int ord = p + 1;
  const int fout = (2 * r - s - p) / 2;
  int last = r - s, first = r - p;
  std::vector<Vec4> temp(2 * p + 1);
  int t = 0;
  double maxDev = 0;
  const int num = std::min(times, s);
  for (t = 0; t < num; ++t) {
    const int off = first - 1;
    temp[0] = Pw[off];
    temp[last + 1 - off] = Pw[last + 1];
    int i = first, j = last, ii = 1, jj = last - off;
    bool remflag = false;
    while (j - i > t) {
      const double alfi = (u - U[i]) / (U[i + ord + t] - U[i]);
      const double alfj = (u - U[j - t]) / (U[j + ord] - U[j - t]);
      temp[ii] = (Pw[i] - (1.0 - alfi) * temp[ii - 1]) / alfi;
      temp[jj] = (Pw[j] - alfj * temp[jj + 1]) / (1.0 - alfj);
      ++i;
      ++ii;
      --j;
      --jj;
    }
    double dev;
    if (j - i < t) {
      dev = glm::length(temp[ii - 1] - temp[jj + 1]);
    } else {
      const double alfi = (u - U[i]) / (U[i + ord + t] - U[i]);
      dev = glm::length(Pw[i] - (alfi * temp[ii + t + 1] + (1.0 - alfi) * temp[ii - 1]));
    }
    remflag = dev <= tol;
    if (!remflag) break;
    maxDev = std::max(maxDev, dev * (1.0 + pmax) / wmin);
    i = first;
    j = last;
    while (j - i > t) {
      Pw[i] = temp[i - off];
      Pw[j] = temp[j - off];
      ++i;
      --j;
    }
    --first;
    ++last;
  }
  if (t > 0) {
    for (int k = r + 1; k <= m; ++k) U[k - t] = U[k];
    U.resize(m + 1 - t);
    int j = fout, i = j;
    for (int k = 1; k < t; ++k) {
      if (k % 2 == 1)
        ++i;
      else
        --j;
    }
    for (int k = i + 1; k <= n; ++k) {
      Pw[j] = Pw[k];
      ++j;
    }
    Pw.resize(n + 1 - t);
  }
  COONS_ASSIGN_OR_RETURN(BSplineCurve c,
                         BSplineCurve::FromHomogeneous(p, std::move(U), Pw, curve.IsRational()));
  return KnotRemoval{std::move(c), t, maxDev};
}

BSplineCurve Clamped(const BSplineCurve& curve) {
  if (IsClamped(curve)) return curve;
  Homog h = ToHomog(curve);
  ClampRaw(h);
  return FromHomog(h);
}

Result<BSplineCurve> ElevateDegree(const BSplineCurve& curve, int times) {
  if (times < 0) return Invalid("degree elevation count (" + std::to_string(times) + ") < 0");
  if (curve.Degree() + times > kMaxDegree) {
    return Invalid("elevated degree (" + std::to_string(curve.Degree() + times) + ") > " +
                   std::to_string(kMaxDegree));
  }
  if (times == 0) return curve;
  const BSplineCurve c = Clamped(curve);
  const int p = c.Degree(), t = times, n = c.NumControlPoints() - 1;
  const auto& U = c.Knots();
  const std::vector<Vec4> Pw = c.HomogeneousControlPoints();
  const int m = n + p + 1, ph = p + t, ph2 = ph / 2;
  std::vector<std::vector<double>> bezalfs(ph + 1, std::vector<double>(p + 1, 0.0));
  bezalfs[0][0] = bezalfs[ph][p] = 1.0;
  for (int i = 1; i <= ph2; ++i) {
    const double inv = 1.0 / Binom(ph, i);
    const int mpi = std::min(p, i);
    for (int j = std::max(0, i - t); j <= mpi; ++j)
      bezalfs[i][j] = inv * Binom(p, j) * Binom(t, i - j);
  }
  for (int i = ph2 + 1; i <= ph - 1; ++i) {
    const int mpi = std::min(p, i);
    for (int j = std::max(0, i - t); j <= mpi; ++j) bezalfs[i][j] = bezalfs[ph - i][p - j];
  }
  // Upper bounds on the output sizes: every distinct interior knot gains t copies.
  const int segs = m;  // generous
  std::vector<double> Uh((m + 1) + (segs + 2) * t + 2, 0.0);
  std::vector<Vec4> Qw((n + 1) + (segs + 2) * t + 2);
  std::vector<Vec4> bpts(p + 1), ebpts(ph + 1), nextbpts(std::max(p - 1, 1));
  std::vector<double> alfs(std::max(p - 1, 1));
  int mh = ph, kind = ph + 1, r = -1, a = p, b = p + 1, cind = 1;
  double ua = U[0];
  Qw[0] = Pw[0];
  for (int i = 0; i <= ph; ++i) Uh[i] = ua;
  for (int i = 0; i <= p; ++i) bpts[i] = Pw[i];
  while (b < m) {
    int i = b;
    while (b < m && U[b] == U[b + 1]) ++b;
    const int mul = b - i + 1;
    mh = mh + mul + t;
    const double ub = U[b];
    const int oldr = r;
    r = p - mul;
    const int lbz = oldr > 0 ? (oldr + 2) / 2 : 1;
    const int rbz = r > 0 ? ph - (r + 1) / 2 : ph;
    if (r > 0) {
      const double numer = ub - ua;
      for (int k = p; k > mul; --k) alfs[k - mul - 1] = numer / (U[a + k] - ua);
      for (int j = 1; j <= r; ++j) {
        const int save = r - j, s = mul + j;
        for (int k = p; k >= s; --k)
          bpts[k] = alfs[k - s] * bpts[k] + (1.0 - alfs[k - s]) * bpts[k - 1];
        nextbpts[save] = bpts[p];
      }
    }
    for (int ii = lbz; ii <= ph; ++ii) {
      ebpts[ii] = Vec4(0.0);
      const int mpi = std::min(p, ii);
      for (int j = std::max(0, ii - t); j <= mpi; ++j) ebpts[ii] += bezalfs[ii][j] * bpts[j];
    }
    if (oldr > 1) {
      int first = kind - 2, last = kind;
      const double den = ub - ua;
      const double bet = (ub - Uh[kind - 1]) / den;
      for (int tr = 1; tr < oldr; ++tr) {
        int ii = first, j = last, kj = j - kind + 1;
        while (j - ii > tr) {
          if (ii < cind) {
            const double alf = (ub - Uh[ii]) / (ua - Uh[ii]);
            Qw[ii] = alf * Qw[ii] + (1.0 - alf) * Qw[ii - 1];
          }
          if (j >= lbz) {
            if (j - tr <= kind - ph + oldr) {
              const double gam = (ub - Uh[j - tr]) / den;
              ebpts[kj] = gam * ebpts[kj] + (1.0 - gam) * ebpts[kj + 1];
            } else {
              ebpts[kj] = bet * ebpts[kj] + (1.0 - bet) * ebpts[kj + 1];
            }
          }
          ++ii;
          --j;
          --kj;
        }
        --first;
        ++last;
      }
    }
    if (a != p) {
      for (int ii = 0; ii < ph - oldr; ++ii) {
        Uh[kind] = ua;
        ++kind;
      }
    }
    for (int j = lbz; j <= rbz; ++j) {
      Qw[cind] = ebpts[j];
      ++cind;
    }
    if (b < m) {
      for (int j = 0; j < r; ++j) bpts[j] = nextbpts[j];
      for (int j = r; j <= p; ++j) bpts[j] = Pw[b - p + j];
      a = b;
      ++b;
      ua = ub;
    } else {
      for (int ii = 0; ii <= ph; ++ii) Uh[kind + ii] = ub;
    }
  }
  const int nh = mh - ph - 1;
  Uh.resize(mh + 1);
  Qw.resize(nh + 1);
  return BSplineCurve::FromHomogeneous(ph, std::move(Uh), Qw, c.IsRational());
}

std::vector<BezierPiece> DecomposeToBezier(const BSplineCurve& curve) {
  Homog h = ToHomog(Clamped(curve));
  const int p = h.p;
  for (double u : InteriorBreakpoints(p, h.U, static_cast<int>(h.Pw.size()))) {
    const int s = Mult(h.U, u);
    InsertRaw(h, u, SpanRight(h.U, u), s, p - s);
  }
  std::vector<BezierPiece> out;
  const int segs = (static_cast<int>(h.Pw.size()) - 1) / p;
  for (int k = 0; k < segs; ++k) {
    std::vector<Vec3> pts(p + 1);
    std::vector<double> w;
    if (h.rational) w.resize(p + 1);
    for (int i = 0; i <= p; ++i) {
      const Vec4& q = h.Pw[k * p + i];
      pts[i] = Vec3(q) / q.w;
      if (h.rational) w[i] = q.w;
    }
    const double t0 = h.U[k * p + p], t1 = h.U[k * p + p + 1];
    out.push_back({BezierCurve::Create(std::move(pts), std::move(w)).value(), t0, t1});
  }
  return out;
}

Result<std::pair<BSplineCurve, BSplineCurve>> Split(const BSplineCurve& curve, double t) {
  const Interval d = curve.Domain();
  if (!std::isfinite(t) || !(t > d.t0 && t < d.t1))
    return Invalid("split parameter " + FormatNumber(t) + " not strictly inside the domain [" +
                   FormatNumber(d.t0) + ", " + FormatNumber(d.t1) + "]");
  Homog h = ToHomog(Clamped(curve));
  const int p = h.p;
  const int s = Mult(h.U, t);
  const int k = SpanRight(h.U, t);
  InsertRaw(h, t, k, s, p - s);
  const int r = p - s;
  // After insertion t occupies indices k-s+1 .. k+r and C(t) is control point k-s.
  std::vector<double> UL(h.U.begin(), h.U.begin() + k + r + 1);
  UL.push_back(t);
  std::vector<Vec4> PL(h.Pw.begin(), h.Pw.begin() + k - s + 1);
  std::vector<double> UR{t};
  UR.insert(UR.end(), h.U.begin() + k - s + 1, h.U.end());
  std::vector<Vec4> PR(h.Pw.begin() + k - s, h.Pw.end());
  COONS_ASSIGN_OR_RETURN(BSplineCurve left, BSplineCurve::FromHomogeneous(p, UL, PL, h.rational));
  COONS_ASSIGN_OR_RETURN(BSplineCurve right, BSplineCurve::FromHomogeneous(p, UR, PR, h.rational));
  return std::make_pair(std::move(left), std::move(right));
}

}  // namespace coons::curves
