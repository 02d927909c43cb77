// SubdivisionSurface::TessellateLimit: Bfr tessellation patterns per cage face, stitched by cage
// edges. Each cage vertex and each cage edge's interior points are evaluated once, from the
// first face that reaches them, and every face indexes those same vertices: adjacent faces meet
// at bit-identical points by construction.

#include <opensubdiv/bfr/tessellation.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "coons/kernel/format.h"
#include "subdivision_impl.h"

namespace coons::surfaces {

namespace {

using kernel::FormatNumber;
using kernel::Vec2;
using kernel::Vec3;

namespace Bfr = osd::Bfr;

constexpr std::uint32_t kNone = UINT32_MAX;
constexpr int kSamples = 32;  // segments sampled per line when estimating a rate

Error Invalid(std::string m) { return Error(ErrorCode::kInvalidArgument, std::move(m)); }

Status CheckOptions(const LimitTessellationOptions& o) {
  if (o.maxRate < 1 || o.maxRate > kMaxTessellationRate) {
    return Invalid("maxRate " + std::to_string(o.maxRate) + " is outside [1, " +
                   std::to_string(kMaxTessellationRate) + "]");
  }
  if (!std::isfinite(o.tolerance) || o.tolerance < 0.0) {
    return Invalid("tolerance " + FormatNumber(o.tolerance) + " is not a finite value >= 0");
  }
  if (o.tolerance == 0.0 && (o.rate < 1 || o.rate > o.maxRate)) {
    return Invalid("rate " + std::to_string(o.rate) + " is outside [1, maxRate " +
                   std::to_string(o.maxRate) + "]");
  }
  return {};
}

// The rate whose chords stay within `tolerance` of the curve through P(uv(t)), t in [0, 1]:
// a chord over dt deviates by about |P''| dt^2 / 8. |P''| is the larger of second differences
// of the samples and, on a straight line in (u, v) (`direction` non-zero), the second partials
// at the samples: the differences smooth away peaks at extraordinary corners, the partials
// catch them. Linear interpolation over a triangle can deviate up to 4/3 of its edges' chord
// deviation (at the centroid, when all three bend the same way), so chords aim at 3/4 of the
// tolerance.
template <typename UVOf>
int LineRate(const LimitSurface& surface, const std::vector<double>& patchPoints, UVOf uvOf,
             Vec2 direction, double tolerance, int maxRate) {
  Vec3 p[kSamples + 1];
  double second = 0.0;  // |P''| per unit t
  for (int k = 0; k <= kSamples; ++k) {
    const Vec2 uv = uvOf(static_cast<double>(k) / kSamples);
    if (direction == Vec2(0.0)) {
      p[k] = EvaluatePosition(surface, patchPoints, uv.x, uv.y);
      continue;
    }
    const LimitPoint lp = EvaluateSurface(surface, patchPoints, uv.x, uv.y);
    p[k] = lp.position;
    const double du = direction.x, dv = direction.y;
    second =
        std::max(second, glm::length(du * du * lp.duu + 2.0 * du * dv * lp.duv + dv * dv * lp.dvv));
  }
  for (int k = 1; k < kSamples; ++k) {
    second = std::max(second, glm::length(p[k - 1] - 2.0 * p[k] + p[k + 1]) * kSamples * kSamples);
  }
  const double rate = std::ceil(std::sqrt(second / (8.0 * 0.75 * tolerance)));
  if (!(rate >= 1.0)) return 1;
  return rate >= maxRate ? maxRate : static_cast<int>(rate);
}

int EdgeLineRate(const LimitSurface& surface, const std::vector<double>& patchPoints,
                 const Bfr::Parameterization& param, int edge, double tolerance, int maxRate) {
  auto uvOf = [&](double t) {
    double uv[2];
    param.GetEdgeCoord(edge, t, uv);
    return Vec2(uv[0], uv[1]);
  };
  // An edge of a face with sub-faces crosses from one sub-face to the next: not one line.
  const Vec2 direction = param.HasSubFaces() ? Vec2(0.0) : uvOf(1.0) - uvOf(0.0);
  return LineRate(surface, patchPoints, uvOf, direction, tolerance, maxRate);
}

// What the face's interior needs: lines across a quad at u, v = 1/4, 1/2, 3/4 and its two
// diagonals (the tessellation's triangles have diagonal edges), and a triangle's medians. Faces
// with sub-faces rely on their edge rates.
int InteriorRate(const LimitSurface& surface, const std::vector<double>& patchPoints,
                 const Bfr::Parameterization& param, double tolerance, int maxRate) {
  int rate = 1;
  auto line = [&](Vec2 from, Vec2 to) {
    rate =
        std::max(rate, LineRate(
                           surface, patchPoints, [&](double t) { return from + t * (to - from); },
                           to - from, tolerance, maxRate));
  };
  if (param.GetType() == Bfr::Parameterization::QUAD) {
    for (double c : {0.25, 0.5, 0.75}) {
      line(Vec2(c, 0.0), Vec2(c, 1.0));
      line(Vec2(0.0, c), Vec2(1.0, c));
    }
    line(Vec2(0.0, 0.0), Vec2(1.0, 1.0));
    line(Vec2(0.0, 1.0), Vec2(1.0, 0.0));
  } else if (param.GetType() == Bfr::Parameterization::TRI) {
    const Vec2 corners[3] = {{0.0, 0.0}, {1.0, 0.0}, {0.0, 1.0}};
    for (int i = 0; i < 3; ++i) {
      line(corners[i], 0.5 * (corners[(i + 1) % 3] + corners[(i + 2) % 3]));
    }
  }
  return rate;
}

// Rates of every cage edge (0 for edges of no face with a limit surface) and, with a tolerance,
// every face's interior rate (0: inferred by Bfr from the edge rates).
struct Rates {
  std::vector<int> edge;
  std::vector<int> inner;
};

Rates ChooseRates(const SubdivisionSurface::Impl& im, const LimitTessellationOptions& o) {
  const SubdivisionCage& cage = im.cage;
  const detail::CageTopology& topo = im.topology;
  Rates rates;
  rates.edge.assign(topo.edges.size(), 0);
  rates.inner.assign(cage.FaceCount(), 0);
  LimitSurface surface;
  std::vector<double> patchPoints;
  for (std::uint32_t f = 0; f < cage.FaceCount(); ++f) {
    const std::size_t begin = topo.faceOffsets[f], n = cage.faceSizes[f];
    if (o.tolerance == 0.0) {
      if (!im.factory->FaceHasLimitSurface(static_cast<int>(f))) continue;
      for (std::size_t i = 0; i < n; ++i) rates.edge[topo.cornerEdges[begin + i]] = o.rate;
      continue;
    }
    if (!im.InitSurface(f, &surface, &patchPoints)) continue;
    const Bfr::Parameterization param = surface.GetParameterization();
    int largest = 1;
    for (std::size_t i = 0; i < n; ++i) {
      const int r =
          EdgeLineRate(surface, patchPoints, param, static_cast<int>(i), o.tolerance, o.maxRate);
      int& edgeRate = rates.edge[topo.cornerEdges[begin + i]];
      edgeRate = std::max(edgeRate, r);
      largest = std::max(largest, r);
    }
    rates.inner[f] =
        std::max(largest, InteriorRate(surface, patchPoints, param, o.tolerance, o.maxRate));
  }
  if (o.tolerance > 0.0) {
    // The inner rate is at least the largest final rate of the face's edges (an edge's rate is
    // the larger of its two faces' estimates).
    for (std::uint32_t f = 0; f < cage.FaceCount(); ++f) {
      if (rates.inner[f] == 0) continue;
      const std::size_t begin = topo.faceOffsets[f], n = cage.faceSizes[f];
      for (std::size_t i = 0; i < n; ++i) {
        rates.inner[f] = std::max(rates.inner[f], rates.edge[topo.cornerEdges[begin + i]]);
      }
    }
  }
  return rates;
}

// The rates Bfr takes for face f: one per edge, then the inner rate when one was chosen.
void FaceRates(const detail::CageTopology& topo, const SubdivisionCage& cage, const Rates& rates,
               std::uint32_t f, std::vector<int>* out) {
  const std::size_t begin = topo.faceOffsets[f], n = cage.faceSizes[f];
  out->clear();
  for (std::size_t i = 0; i < n; ++i) out->push_back(rates.edge[topo.cornerEdges[begin + i]]);
  if (rates.inner[f] > 0) out->push_back(rates.inner[f]);
}

// The tessellation's vertex count, from the patterns alone (nothing evaluated).
std::size_t CountVertices(const SubdivisionSurface::Impl& im, const Rates& rates) {
  const SubdivisionCage& cage = im.cage;
  const detail::CageTopology& topo = im.topology;
  std::vector<std::uint8_t> used(cage.VertexCount(), 0);
  std::size_t count = 0;
  std::vector<int> faceRates;
  for (std::uint32_t f = 0; f < cage.FaceCount(); ++f) {
    if (!im.factory->FaceHasLimitSurface(static_cast<int>(f))) continue;
    for (std::size_t i = topo.faceOffsets[f]; i < topo.faceOffsets[f + 1]; ++i) {
      count += used[cage.faceVertices[i]] ? 0 : 1;
      used[cage.faceVertices[i]] = 1;
    }
    FaceRates(topo, cage, rates, f, &faceRates);
    const Bfr::Tessellation tess(im.FaceParameterization(f), static_cast<int>(faceRates.size()),
                                 faceRates.data());
    if (tess.IsValid()) count += static_cast<std::size_t>(tess.GetNumInteriorCoords());
  }
  for (int r : rates.edge) count += r > 1 ? static_cast<std::size_t>(r - 1) : 0;
  return count;
}

Error TooLarge() {
  return Error(ErrorCode::kLimitExceeded, "the limit tessellation would have over " +
                                              std::to_string(kMaxTessellationVertices) +
                                              " vertices: lower the rate or raise the tolerance");
}

}  // namespace

Result<LimitTessellation> SubdivisionSurface::TessellateLimit(
    const LimitTessellationOptions& options) const {
  COONS_RETURN_IF_ERROR(CheckOptions(options));
  const Impl& im = *impl_;
  const SubdivisionCage& cage = im.cage;
  const detail::CageTopology& topo = im.topology;
  const Rates rates = ChooseRates(im, options);
  if (CountVertices(im, rates) > kMaxTessellationVertices) return TooLarge();

  LimitTessellation out;
  std::vector<std::uint32_t> vertexIndex(cage.VertexCount(), kNone);
  std::vector<std::uint32_t> edgeFirst(topo.edges.size(), kNone);  // first interior point
  std::vector<std::uint32_t> edgeFrom(topo.edges.size(), kNone);   // the direction it was made
  auto addVertex = [&](const LimitSurface& s, const std::vector<double>& pp, std::uint32_t face,
                       double u, double v) {
    out.mesh.positions.push_back(EvaluatePosition(s, pp, u, v));
    out.sites.push_back({face, Vec2(u, v)});
    return static_cast<std::uint32_t>(out.mesh.positions.size() - 1);
  };

  LimitSurface surface;
  std::vector<double> patchPoints, coords;
  std::vector<int> faceRates, facets;
  std::vector<std::uint32_t> boundary;
  const Bfr::Tessellation::Options tessOptions = Bfr::Tessellation::Options().SetFacetSize(3);
  for (std::uint32_t f = 0; f < cage.FaceCount(); ++f) {
    if (!im.InitSurface(f, &surface, &patchPoints)) continue;
    const std::size_t begin = topo.faceOffsets[f], n = cage.faceSizes[f];
    FaceRates(topo, cage, rates, f, &faceRates);
    const Bfr::Parameterization param = surface.GetParameterization();
    Bfr::Tessellation tess(param, static_cast<int>(faceRates.size()), faceRates.data(),
                           tessOptions);
    if (!tess.IsValid()) {
      return Error(ErrorCode::kInternal,
                   "face " + std::to_string(f) + ": OpenSubdiv refused the tessellation rates");
    }
    const int nb = tess.GetNumBoundaryCoords(), ni = tess.GetNumInteriorCoords();
    coords.resize(2 * static_cast<std::size_t>(nb + ni));
    tess.GetCoords(coords.data());

    // Boundary coordinates run corner 0, edge 0's points, corner 1, edge 1's points, ...
    boundary.assign(static_cast<std::size_t>(nb), kNone);
    std::size_t pos = 0;
    for (std::size_t i = 0; i < n; ++i) {
      double corner[2];
      param.GetVertexCoord(static_cast<int>(i), corner);
      if (pos >= boundary.size() || coords[2 * pos] != corner[0] ||
          coords[2 * pos + 1] != corner[1]) {
        return Error(ErrorCode::kInternal, "face " + std::to_string(f) +
                                               ": unexpected order of the tessellation's "
                                               "boundary points");
      }
      const std::uint32_t v = cage.faceVertices[begin + i];
      if (vertexIndex[v] == kNone) {
        vertexIndex[v] = addVertex(surface, patchPoints, f, coords[2 * pos], coords[2 * pos + 1]);
      }
      boundary[pos++] = vertexIndex[v];
      const std::uint32_t e = topo.cornerEdges[begin + i];
      const std::size_t inside =
          static_cast<std::size_t>(tess.GetNumEdgeCoords(static_cast<int>(i)));
      if (edgeFirst[e] == kNone) {
        edgeFrom[e] = v;
        edgeFirst[e] = static_cast<std::uint32_t>(out.mesh.positions.size());
        for (std::size_t k = 0; k < inside; ++k) {
          addVertex(surface, patchPoints, f, coords[2 * (pos + k)], coords[2 * (pos + k) + 1]);
        }
      }
      for (std::size_t k = 0; k < inside; ++k) {
        const std::size_t along = edgeFrom[e] == v ? k : inside - 1 - k;
        boundary[pos + k] = edgeFirst[e] + static_cast<std::uint32_t>(along);
      }
      pos += inside;
    }
    if (pos != boundary.size()) {
      return Error(ErrorCode::kInternal,
                   "face " + std::to_string(f) + ": the tessellation's boundary point count " +
                       std::to_string(nb) + " is not the edges' sum " + std::to_string(pos));
    }
    const auto interiorBase = static_cast<std::uint32_t>(out.mesh.positions.size());
    for (int j = 0; j < ni; ++j) {
      addVertex(surface, patchPoints, f, coords[2 * (nb + j)], coords[2 * (nb + j) + 1]);
    }
    facets.resize(3 * static_cast<std::size_t>(tess.GetNumFacets()));
    tess.GetFacets(facets.data());
    for (std::size_t t = 0; t < facets.size(); t += 3) {
      kernel::Triangle tri;
      std::array<Vec2, 3> uvs;
      for (int c = 0; c < 3; ++c) {
        const int idx = facets[t + c];
        tri[c] = idx < nb ? boundary[idx] : interiorBase + static_cast<std::uint32_t>(idx - nb);
        uvs[c] = Vec2(coords[2 * idx], coords[2 * idx + 1]);
      }
      out.mesh.triangles.push_back(tri);
      out.triangleFaces.push_back(f);
      out.triangleUVs.push_back(uvs);
    }
  }
  for (std::size_t e = 0; e < topo.edges.size(); ++e) {
    if (rates.edge[e] > 0)
      out.edgeRates.push_back({topo.edges[e][0], topo.edges[e][1], rates.edge[e]});
  }
  return out;
}

}  // namespace coons::surfaces
