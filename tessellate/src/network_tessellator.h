#pragma once
// The tessellator's state: the network's edges with their samples, each patch's grid lines,
// and the per-patch triangles, refined in rounds until every triangle passes its check.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "coons/kernel/math.h"
#include "coons/kernel/mesh.h"
#include "coons/kernel/result.h"
#include "coons/surfaces/patch_network.h"
#include "coons/tessellate/surface_tessellation.h"
#include "patch_evaluator.h"

namespace coons::tessellate::detail {

/// Vertex indices with this bit set name a patch's own interior vertex.
inline constexpr std::uint32_t kLocalVertex = 1u << 31;

/// One network edge: samples in its owner's edge parameter, with their vertex indices
/// (a collapsed edge has the single vertex twice).
struct NetEdge {
  surfaces::EdgeRef owner;
  bool collapsed = false;
  std::vector<double> t;
  std::vector<std::uint32_t> vertex;
  std::vector<int> patches;  // the patches beside it
};

/// A patch side's view of its edge.
struct SideRef {
  int edge = 0;
  bool mirrored = false;  // the side's parameter runs opposite to the owner's
};

/// A point of a ring strip: vertex, normalized patch parameters, position.
struct RingPoint {
  std::uint32_t vertex;
  kernel::Vec2 st;
};

/// One patch's triangles; st are normalized parameters in [0, 1]^2.
struct Piece {
  std::vector<kernel::Vec3> inner;
  std::vector<kernel::Triangle> triangles;
  std::vector<std::array<kernel::Vec2, 3>> st;
};

/// A patch's chosen line densities at its probes, for the edges beside it.
struct PatchDensity {
  std::vector<double> xu, ru, xv, rv;
};

/// Refinement requests of one round.
struct Requests {
  std::vector<std::vector<double>> u, v;  // new grid lines per patch
  std::vector<std::vector<double>> edge;  // new samples per edge, owner parameter
  bool Empty() const;
};

class NetworkTessellator {
 public:
  NetworkTessellator(const surfaces::PatchNetwork& network, double eps, double angular);
  /// Sets up corners, edges and grid lines from the densities. Errors: kLimitExceeded when
  /// the estimated triangle count is over `maxTriangles`.
  Status Plan(std::uint64_t maxTriangles);
  /// The triangles the densities ask for (no lines placed).
  double Estimate();
  /// Builds every patch and refines until all triangles pass (or the round limit). Errors:
  /// kLimitExceeded when refinement would pass the triangle limit.
  Status Refine();
  SurfaceMesh Assemble(MeshOrientation orientation) const;

 private:
  Status SetUpEdges();
  // False when the edge would need more samples than the triangle limit.
  bool SampleEdge(NetEdge& e);
  // Places the patch's grid lines unless they would make more than `budget` triangles;
  // returns the estimated triangle count either way.
  double PlanPatch(int p, double budget);
  Error TooMany(const std::string& where) const;
  std::vector<RingPoint> SidePoints(int p, surfaces::PatchSide side) const;
  void BuildPatch(int p, Requests& req);
  void Zip(int p, surfaces::PatchSide side, const std::vector<RingPoint>& outer,
           const std::vector<RingPoint>& inner, bool collapsed, Piece& piece, Requests& req);
  void AddTriangle(int p, const std::array<RingPoint, 3>& c, Piece& piece, Requests& req,
                   int ringSide);
  kernel::Vec3 Position(const Piece& piece, std::uint32_t v) const;
  void Apply(Requests& req, std::vector<char>& dirty);
  std::uint32_t NewVertex(const kernel::Vec3& p);

  const surfaces::PatchNetwork& net_;
  std::vector<PatchEvaluator> evals_;
  double eps_, angular_;
  std::vector<kernel::Vec3> positions_;      // corners and edge samples
  std::vector<std::uint32_t> cornerVertex_;  // patch * 4 + corner
  std::vector<NetEdge> edges_;
  std::vector<SideRef> sides_;  // patch * 4 + side
  std::vector<std::vector<double>> lu_, lv_;
  std::vector<PatchDensity> density_;
  std::vector<Piece> pieces_;
  int rounds_ = 0;
  bool converged_ = true;
  double maxTriangles_ = 0.0;
};

}  // namespace coons::tessellate::detail
