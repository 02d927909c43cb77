#include "coons/surfaces/subdivision_surface.h"

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>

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

namespace Far = osd::Far;
namespace Sdc = osd::Sdc;
namespace Bfr = osd::Bfr;

using RefinerFactory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;

Error Invalid(std::string m) { return Error(ErrorCode::kInvalidArgument, std::move(m)); }

// A refined point as PrimvarRefiner reads and writes it.
struct RefinedPoint {
  double x = 0.0, y = 0.0, z = 0.0;
  void Clear(void* = nullptr) { x = y = z = 0.0; }
  void AddWithWeight(const RefinedPoint& p, double w) {
    x += w * p.x;
    y += w * p.y;
    z += w * p.z;
  }
};

float OsdSharpness(double s) {
  return static_cast<float>(std::min(s, static_cast<double>(Sdc::Crease::SHARPNESS_INFINITE)));
}

Sdc::Options SchemeOptions(const SubdivisionOptions& options) {
  Sdc::Options sdc;
  switch (options.boundary) {
    case BoundaryRule::kNone:
      sdc.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_NONE);
      break;
    case BoundaryRule::kEdgesOnly:
      sdc.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_ONLY);
      break;
    case BoundaryRule::kEdgesAndCorners:
      sdc.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
      break;
  }
  sdc.SetCreasingMethod(options.creases == CreaseRule::kChaikin ? Sdc::Options::CREASE_CHAIKIN
                                                                : Sdc::Options::CREASE_UNIFORM);
  return sdc;
}

Status CheckOptions(const SubdivisionOptions& o) {
  if (o.scheme != SubdivisionScheme::kCatmullClark && o.scheme != SubdivisionScheme::kLoop) {
    return Invalid("unknown subdivision scheme " + std::to_string(static_cast<int>(o.scheme)));
  }
  if (o.boundary != BoundaryRule::kNone && o.boundary != BoundaryRule::kEdgesOnly &&
      o.boundary != BoundaryRule::kEdgesAndCorners) {
    return Invalid("unknown boundary rule " + std::to_string(static_cast<int>(o.boundary)));
  }
  if (o.creases != CreaseRule::kUniform && o.creases != CreaseRule::kChaikin) {
    return Invalid("unknown crease rule " + std::to_string(static_cast<int>(o.creases)));
  }
  return {};
}

const char* ToString(BoundaryRule rule) {
  switch (rule) {
    case BoundaryRule::kNone:
      return "none";
    case BoundaryRule::kEdgesOnly:
      return "edges only";
    case BoundaryRule::kEdgesAndCorners:
      return "edges and corners";
  }
  return "?";
}

// Faces after `levels` rounds, or SIZE_MAX when over kMaxRefinedFaces.
std::size_t RefinedFaceCount(const SubdivisionCage& cage, SubdivisionScheme scheme, int levels) {
  std::size_t faces = cage.FaceCount();
  for (int l = 0; l < levels; ++l) {
    // A Catmull-Clark face of N corners gives N quads; a Loop triangle gives 4 triangles.
    faces = (l == 0 && scheme == SubdivisionScheme::kCatmullClark) ? cage.faceVertices.size()
                                                                   : faces * 4;
    if (faces > kMaxRefinedFaces) return SIZE_MAX;
  }
  return faces;
}

// The level's faces, positions and remaining sharpness as a cage.
SubdivisionCage LevelToCage(const Far::TopologyLevel& level, const RefinedPoint* points,
                            const SubdivisionOptions& options, bool withSharpness) {
  SubdivisionCage out;
  out.positions.resize(static_cast<std::size_t>(level.GetNumVertices()));
  for (std::size_t v = 0; v < out.positions.size(); ++v) {
    out.positions[v] = Vec3(points[v].x, points[v].y, points[v].z);
  }
  out.faceSizes.reserve(static_cast<std::size_t>(level.GetNumFaces()));
  // Refined faces are all quads (Catmull-Clark) or all triangles (Loop).
  out.faceVertices.reserve(static_cast<std::size_t>(level.GetNumFaces()) *
                           (options.scheme == SubdivisionScheme::kLoop ? 3 : 4));
  for (int f = 0; f < level.GetNumFaces(); ++f) {
    Far::ConstIndexArray fv = level.GetFaceVertices(f);
    out.faceSizes.push_back(static_cast<std::uint32_t>(fv.size()));
    for (int i = 0; i < fv.size(); ++i)
      out.faceVertices.push_back(static_cast<std::uint32_t>(fv[i]));
  }
  if (!withSharpness) return out;
  for (int e = 0; e < level.GetNumEdges(); ++e) {
    const float s = level.GetEdgeSharpness(e);
    // Boundary edges are sharp by the boundary rule, not by the caller.
    if (s <= 0.0f || level.IsEdgeBoundary(e)) continue;
    Far::ConstIndexArray ev = level.GetEdgeVertices(e);
    const auto a = static_cast<std::uint32_t>(ev[0]), b = static_cast<std::uint32_t>(ev[1]);
    out.sharpEdges.push_back({std::min(a, b), std::max(a, b), static_cast<double>(s)});
  }
  for (int v = 0; v < level.GetNumVertices(); ++v) {
    const float s = level.GetVertexSharpness(v);
    if (s <= 0.0f) continue;
    // Corners of one face are sharp by the kEdgesAndCorners rule.
    if (options.boundary == BoundaryRule::kEdgesAndCorners && level.IsVertexBoundary(v) &&
        level.GetVertexFaces(v).size() == 1) {
      continue;
    }
    out.sharpVertices.push_back({static_cast<std::uint32_t>(v), static_cast<double>(s)});
  }
  return out;
}

// Whether (u, v) lies in the face's domain (closed, with a rounding allowance for sub-faces).
bool InDomain(const Bfr::Parameterization& param, double u, double v) {
  switch (param.GetType()) {
    case Bfr::Parameterization::QUAD:
      return u >= 0.0 && u <= 1.0 && v >= 0.0 && v <= 1.0;
    case Bfr::Parameterization::TRI:
      return u >= 0.0 && v >= 0.0 && u + v <= 1.0 + 1e-15;
    case Bfr::Parameterization::QUAD_SUBFACES: {
      const double uv[2] = {u, v};
      double local[2];
      const int sub = param.ConvertCoordToNormalizedSubFace(uv, local);
      constexpr double kSlack = 1e-12;
      return sub >= 0 && sub < param.GetFaceSize() && local[0] >= -kSlack &&
             local[0] <= 1.0 + kSlack && local[1] >= -kSlack && local[1] <= 1.0 + kSlack;
    }
  }
  return false;
}

}  // namespace

bool SubdivisionSurface::Impl::InitSurface(std::uint32_t face, LimitSurface* surface,
                                           std::vector<double>* patchPoints) const {
  if (!factory->InitVertexSurface<double>(static_cast<int>(face), surface)) return false;
  patchPoints->resize(3 * static_cast<std::size_t>(surface->GetNumPatchPoints()));
  surface->PreparePatchPoints(flatPositions.data(), LimitSurface::PointDescriptor(3),
                              patchPoints->data(), LimitSurface::PointDescriptor(3));
  return true;
}

LimitPoint EvaluateSurface(const LimitSurface& surface, const std::vector<double>& patchPoints,
                           double u, double v) {
  const double uv[2] = {u, v};
  double p[3], du[3], dv[3], duu[3], duv[3], dvv[3];
  surface.Evaluate(uv, patchPoints.data(), LimitSurface::PointDescriptor(3), p, du, dv, duu, duv,
                   dvv);
  LimitPoint out;
  out.position = Vec3(p[0], p[1], p[2]);
  out.du = Vec3(du[0], du[1], du[2]);
  out.dv = Vec3(dv[0], dv[1], dv[2]);
  out.duu = Vec3(duu[0], duu[1], duu[2]);
  out.duv = Vec3(duv[0], duv[1], duv[2]);
  out.dvv = Vec3(dvv[0], dvv[1], dvv[2]);
  const Vec3 n = glm::cross(out.du, out.dv);
  const double len = glm::length(n);
  out.normal = len > 0.0 && std::isfinite(len) ? n / len : Vec3(0.0);
  return out;
}

Vec3 EvaluatePosition(const LimitSurface& surface, const std::vector<double>& patchPoints, double u,
                      double v) {
  const double uv[2] = {u, v};
  double p[3];
  surface.Evaluate(uv, patchPoints.data(), LimitSurface::PointDescriptor(3), p);
  return Vec3(p[0], p[1], p[2]);
}

Result<SubdivisionSurface> SubdivisionSurface::Create(SubdivisionCage cage,
                                                      const SubdivisionOptions& options) {
  COONS_RETURN_IF_ERROR(CheckOptions(options));
  COONS_ASSIGN_OR_RETURN(detail::CageTopology topology,
                         detail::BuildCageTopology(cage, options.scheme));
  auto impl = std::make_shared<Impl>();
  impl->options = options;

  std::vector<int> vertsPerFace(cage.faceSizes.begin(), cage.faceSizes.end());
  std::vector<Far::Index> faceIndices(cage.faceVertices.begin(), cage.faceVertices.end());
  std::vector<Far::Index> creasePairs;
  std::vector<float> creaseWeights;
  for (const EdgeSharpness& e : cage.sharpEdges) {
    if (e.sharpness <= 0.0) continue;
    creasePairs.push_back(static_cast<Far::Index>(e.a));
    creasePairs.push_back(static_cast<Far::Index>(e.b));
    creaseWeights.push_back(OsdSharpness(e.sharpness));
  }
  std::vector<Far::Index> cornerIndices;
  std::vector<float> cornerWeights;
  for (const VertexSharpness& s : cage.sharpVertices) {
    if (s.sharpness <= 0.0) continue;
    cornerIndices.push_back(static_cast<Far::Index>(s.vertex));
    cornerWeights.push_back(OsdSharpness(s.sharpness));
  }
  Far::TopologyDescriptor desc;
  desc.numVertices = static_cast<int>(cage.VertexCount());
  desc.numFaces = static_cast<int>(cage.FaceCount());
  desc.numVertsPerFace = vertsPerFace.data();
  desc.vertIndicesPerFace = faceIndices.data();
  desc.numCreases = static_cast<int>(creaseWeights.size());
  desc.creaseVertexIndexPairs = creasePairs.data();
  desc.creaseWeights = creaseWeights.data();
  desc.numCorners = static_cast<int>(cornerWeights.size());
  desc.cornerVertexIndices = cornerIndices.data();
  desc.cornerWeights = cornerWeights.data();

  const Sdc::SchemeType scheme =
      options.scheme == SubdivisionScheme::kLoop ? Sdc::SCHEME_LOOP : Sdc::SCHEME_CATMARK;
  impl->base.reset(
      RefinerFactory::Create(desc, RefinerFactory::Options(scheme, SchemeOptions(options))));
  if (!impl->base) {
    return Error(ErrorCode::kInternal, "OpenSubdiv could not build the topology of a valid cage");
  }
  impl->factory = std::make_unique<SurfaceFactory>(*impl->base);
  impl->flatPositions.reserve(3 * cage.VertexCount());
  for (const Vec3& p : cage.positions)
    impl->flatPositions.insert(impl->flatPositions.end(), {p.x, p.y, p.z});
  impl->topology = std::move(topology);
  impl->cage = std::move(cage);
  return SubdivisionSurface(std::move(impl));
}

const SubdivisionCage& SubdivisionSurface::Cage() const { return impl_->cage; }
const SubdivisionOptions& SubdivisionSurface::Options() const { return impl_->options; }

Result<SubdivisionCage> SubdivisionSurface::Refine(int levels) const {
  if (levels < 0 || levels > kMaxRefinementLevel) {
    return Invalid("refinement level " + std::to_string(levels) + " is outside [0, " +
                   std::to_string(kMaxRefinementLevel) + "]");
  }
  if (RefinedFaceCount(impl_->cage, impl_->options.scheme, levels) == SIZE_MAX) {
    return Error(ErrorCode::kLimitExceeded,
                 std::to_string(levels) + " levels of " + ToString(impl_->options.scheme) + " on " +
                     std::to_string(impl_->cage.FaceCount()) + " faces give over " +
                     std::to_string(kMaxRefinedFaces) + " faces");
  }
  if (levels == 0) return impl_->cage;
  // A refiner of its own sharing the base level, so that concurrent calls do not interfere.
  std::unique_ptr<Far::TopologyRefiner> refiner(RefinerFactory::Create(*impl_->base));
  if (!refiner) return Error(ErrorCode::kInternal, "OpenSubdiv could not copy the topology");
  // Sharpness left at the last level is read from its edges, which need the last level's full
  // topology; without any sharpness in the cage there is none to read, and skipping that
  // topology (the largest level's edge and vertex relations) saves about a third of the time.
  const bool carrySharpness =
      std::any_of(impl_->cage.sharpEdges.begin(), impl_->cage.sharpEdges.end(),
                  [](const EdgeSharpness& e) { return e.sharpness > 0.0; }) ||
      std::any_of(impl_->cage.sharpVertices.begin(), impl_->cage.sharpVertices.end(),
                  [](const VertexSharpness& v) { return v.sharpness > 0.0; });
  Far::TopologyRefiner::UniformOptions uniform(levels);
  uniform.fullTopologyInLastLevel = carrySharpness;
  refiner->RefineUniform(uniform);

  std::vector<RefinedPoint> points(static_cast<std::size_t>(refiner->GetNumVerticesTotal()));
  for (std::size_t v = 0; v < impl_->cage.VertexCount(); ++v) {
    const Vec3& p = impl_->cage.positions[v];
    points[v] = {p.x, p.y, p.z};
  }
  Far::PrimvarRefinerReal<double> primvars(*refiner);
  RefinedPoint* src = points.data();
  for (int level = 1; level <= levels; ++level) {
    RefinedPoint* dst = src + refiner->GetLevel(level - 1).GetNumVertices();
    primvars.Interpolate(level, src, dst);
    src = dst;
  }
  return LevelToCage(refiner->GetLevel(levels), src, impl_->options, carrySharpness);
}

Result<kernel::Mesh> SubdivisionSurface::RefineToMesh(int levels) const {
  COONS_ASSIGN_OR_RETURN(SubdivisionCage refined, Refine(levels));
  return TriangulateCage(refined);
}

bool SubdivisionSurface::HasLimitSurface(std::uint32_t face) const {
  return face < impl_->cage.FaceCount() &&
         impl_->factory->FaceHasLimitSurface(static_cast<int>(face));
}

Result<Vec2> SubdivisionSurface::FaceCornerUV(std::uint32_t face, std::uint32_t corner) const {
  if (face >= impl_->cage.FaceCount()) {
    return Invalid("face " + std::to_string(face) + " is out of range (" +
                   std::to_string(impl_->cage.FaceCount()) + " faces)");
  }
  if (corner >= impl_->cage.faceSizes[face]) {
    return Invalid("face " + std::to_string(face) + " has no corner " + std::to_string(corner) +
                   " (" + std::to_string(impl_->cage.faceSizes[face]) + " corners)");
  }
  double uv[2];
  impl_->FaceParameterization(face).GetVertexCoord(static_cast<int>(corner), uv);
  return Vec2(uv[0], uv[1]);
}

Result<Vec2> SubdivisionSurface::FaceEdgeUV(std::uint32_t face, std::uint32_t edge,
                                            double t) const {
  COONS_RETURN_IF_ERROR(FaceCornerUV(face, edge));
  if (!(t >= 0.0 && t <= 1.0)) {
    return Invalid("face " + std::to_string(face) + " edge " + std::to_string(edge) +
                   ": parameter " + FormatNumber(t) + " is outside [0, 1]");
  }
  double uv[2];
  impl_->FaceParameterization(face).GetEdgeCoord(static_cast<int>(edge), t, uv);
  return Vec2(uv[0], uv[1]);
}

Result<LimitPoint> SubdivisionSurface::EvaluateLimit(std::uint32_t face, double u, double v) const {
  if (face >= impl_->cage.FaceCount()) {
    return Invalid("face " + std::to_string(face) + " is out of range (" +
                   std::to_string(impl_->cage.FaceCount()) + " faces)");
  }
  const std::string where =
      "face " + std::to_string(face) + " at (" + FormatNumber(u) + ", " + FormatNumber(v) + ")";
  if (!std::isfinite(u) || !std::isfinite(v) ||
      !InDomain(impl_->FaceParameterization(face), u, v)) {
    return Invalid(where + ": (u, v) is outside the face's domain");
  }
  LimitSurface surface;
  std::vector<double> patchPoints;
  if (!impl_->InitSurface(face, &surface, &patchPoints)) {
    return Error(ErrorCode::kGeometry, "face " + std::to_string(face) +
                                           " has no limit surface (boundary rule " +
                                           ToString(impl_->options.boundary) + ")");
  }
  return EvaluateSurface(surface, patchPoints, u, v);
}

}  // namespace coons::surfaces
