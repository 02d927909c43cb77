// coons info X.bpt, coons stitch IN.bpt -o OUT.bpt
#include "network_commands.h"

#include <cstdio>
#include <filesystem>
#include <memory>

#include "commands.h"
#include "coons/io/bpt_format.h"
#include "coons/surfaces/patch_network.h"
#include "coons/surfaces/stitch_repair.h"

namespace coons::app {

namespace {

using surfaces::Continuity;
using surfaces::PatchNetwork;

// The patches and their network, or the error with the file named.
struct LoadedNetwork {
  std::vector<surfaces::BezierSurface> bezier;
  std::optional<PatchNetwork> network;
};

Result<LoadedNetwork> LoadNetwork(const std::string& path, surfaces::NetworkOptions options) {
  LoadedNetwork out;
  COONS_ASSIGN_OR_RETURN(out.bezier, io::ReadBpt(path));
  Result<PatchNetwork> net = PatchNetwork::FromBezier(out.bezier, options);
  if (!net.ok()) return Error(net.error().code(), path + ": " + net.error().message());
  out.network = std::move(net).value();
  return out;
}

std::string EdgeList(const std::vector<surfaces::EdgeRef>& edges) {
  std::string s;
  for (const surfaces::EdgeRef& e : edges)
    s += (s.empty() ? "" : ", ") + std::to_string(e.patch) + " " + surfaces::ToString(e.side);
  return s;
}

// `label` is "file:           " or "network:        ".
void PrintTopology(const char* label, const std::string& path, const PatchNetwork& net) {
  int reversed = 0, consistent = 0;
  for (const surfaces::SharedEdge& e : net.SharedEdges())
    reversed += e.reversed, consistent += e.consistentOrientation;
  const kernel::AABB box = net.ControlBox();
  std::printf("%s%s\n", label, path.c_str());
  std::printf("patches:        %zu\n", net.Patches().size());
  std::printf("control box:    [%.10g, %.10g, %.10g] .. [%.10g, %.10g, %.10g]\n", box.min.x,
              box.min.y, box.min.z, box.max.x, box.max.y, box.max.z);
  std::printf("shared edges:   %zu (%zu same order, %d reversed; %d consistently oriented)\n",
              net.SharedEdges().size(), net.SharedEdges().size() - reversed, reversed, consistent);
  std::printf("free edges:     %zu%s%s\n", net.FreeEdges().size(),
              net.FreeEdges().empty() ? "" : ": ", EdgeList(net.FreeEdges()).c_str());
  std::printf("collapsed:      %zu%s%s\n", net.CollapsedEdges().size(),
              net.CollapsedEdges().empty() ? "" : ": ", EdgeList(net.CollapsedEdges()).c_str());
  std::printf("closed:         %s\n", net.IsClosed() ? "yes" : "no");
}

void PrintSummary(const char* label, const surfaces::ContinuityReport& r) {
  std::printf(
      "%s C1 %d, G1 %d (of which C1 with a constant ratio k != 1: %d), C0 %d, none %d; "
      "G2 %d\n",
      label, r.Count(Continuity::kC1), r.Count(Continuity::kG1), r.CountScaledC1(),
      r.Count(Continuity::kC0), r.Count(Continuity::kNone), r.CountG2());
}

void PrintReport(const surfaces::ContinuityReport& r) {
  const surfaces::ContinuityOptions& o = r.options;
  std::printf(
      "continuity:     %d samples per span and golden-section refinement; tolerances "
      "gap %.3g, angle %.3g deg, cross %.3g, curvature %.3g (relative)\n",
      o.samplesPerSpan, r.gapTolerance, o.angleDegrees, o.crossRelative, o.curvatureRelative);
  std::printf(
      "  edge (a / b)      verdict            gap @t          angle deg @t    "
      "|da+db| @t      rel @t          ratio |da|/|db|      curvature rel @t\n");
  for (const surfaces::EdgeContinuity& e : r.edges) {
    char edge[64];
    std::snprintf(edge, sizeof edge, "%d %s / %d %s%s", e.edge.a.patch,
                  surfaces::ToString(e.edge.a.side), e.edge.b.patch,
                  surfaces::ToString(e.edge.b.side), e.edge.reversed ? " r" : "");
    std::printf(
        "  %-17s %-18s %-9.3g@%-5.3f %-9.3g@%-5.3f %-9.3g@%-5.3f %-9.3g@%-5.3f "
        "%-9.4g..%-9.4g %-9.3g@%-5.3f%s\n",
        edge, e.Verdict().c_str(), e.gap.value, e.gap.t, e.angleDegrees.value, e.angleDegrees.t,
        e.crossMismatch.value, e.crossMismatch.t, e.crossMismatchRelative.value,
        e.crossMismatchRelative.t, e.ratioMin, e.ratioMax, e.curvatureRelative.value,
        e.curvatureRelative.t, e.limitNormalSamples > 0 ? " (limit normal at a pole)" : "");
  }
  PrintSummary("summary:       ", r);
}

Result<surfaces::ContinuityReport> Measure(const PatchNetwork& net,
                                           const surfaces::ContinuityOptions& o) {
  return surfaces::MeasureContinuity(net, o);
}

}  // namespace

bool IsPatchNetworkFile(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".bpt";
}

void AddNetworkInfoOptions(CLI::App* cmd, NetworkInfoOptions& o) {
  cmd->add_option("--match-tolerance", o.matchTolerance,
                  "Patch networks (.bpt): boundary edges whose control points are within this "
                  "distance are one shared edge (default 0: exact; edges that miss by less than "
                  "1e-6 of the control box are an error naming them and the gap)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--samples", o.continuity.samplesPerSpan,
                  "Patch networks: samples per knot span along each shared edge (default 64, "
                  "both ends included, each maximum then refined)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--gap-tolerance", o.continuity.gapRelative,
                  "Patch networks: C0 when the largest gap is at most this fraction of the "
                  "control box diagonal (default 1e-9)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--angle-tolerance", o.continuity.angleDegrees,
                  "Patch networks: G1 when the largest kink between the tangent planes is at "
                  "most this many degrees (default 0.001)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--cross-tolerance", o.continuity.crossRelative,
                  "Patch networks: C1 when |da + db| / max(|da|, |db|) of the cross-boundary "
                  "derivatives is at most this (default 1e-5)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--curvature-tolerance", o.continuity.curvatureRelative,
                  "Patch networks: G2 when the relative difference of the normal curvatures "
                  "across the edge is at most this (default 0.001)")
      ->check(CLI::NonNegativeNumber);
}

int RunNetworkInfo(const std::string& path, const NetworkInfoOptions& o) {
  Result<LoadedNetwork> loaded = LoadNetwork(path, {.matchTolerance = o.matchTolerance});
  if (!loaded.ok()) return ReportError(loaded.error());
  const PatchNetwork& net = *loaded->network;
  PrintTopology("file:           ", path, net);
  Result<surfaces::ContinuityReport> report = Measure(net, o.continuity);
  if (!report.ok()) return ReportError(report.error());
  PrintReport(*report);
  return kExitOk;
}

int PrintSceneNetworks(const std::vector<SceneNetwork>& networks, const NetworkInfoOptions& o) {
  for (std::size_t i = 0; i < networks.size(); ++i) {
    const SceneNetwork& n = networks[i];
    std::printf("\npatch network %zu of %zu\n", i + 1, networks.size());
    std::string where = n.name;
    if (!n.loc.file.empty()) where += " (" + n.loc.ToString() + ")";
    PrintTopology("network:        ", where, *n.network);
    Result<surfaces::ContinuityReport> report = Measure(*n.network, o.continuity);
    if (!report.ok()) {
      Error e = report.error();
      return ReportError(Error(e.code(), n.name + ": " + e.message()).At(n.loc));
    }
    PrintReport(*report);
  }
  return kExitOk;
}

void AddStitchCommand(CLI::App& app, int& exitCode) {
  struct Opts {
    std::string input, output, continuity = "G1";
    double tolerance = -1.0;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = AddSubcommand(
      app, "stitch", "Repair a bicubic patch network (.bpt) so every shared edge is C0, G1 or C1",
      "Read a patch network (.bpt), find its shared edges (boundary control rows that match\n"
      "within --tolerance, in either order) and move the control rows beside them by the\n"
      "smallest total squared distance that makes every shared edge exactly:\n"
      "  C0  the two boundary rows coincide;\n"
      "  G1  and the cross-boundary control points are collinear with the boundary point\n"
      "      between them, at one ratio per seam line (edges that continue each other\n"
      "      through a vertex of four patches share it): C1 after a linear reparametrization;\n"
      "  C1  and at ratio 1 (the cross derivatives are equal and opposite).\n"
      "All edges are solved together, so corners shared by several edges get one answer;\n"
      "collapsed edges stay collapsed. Prints every point that moved and how far, the\n"
      "residual of the conditions, and the continuity report of the result; writes the\n"
      "result atomically to -o. Exit codes: 0 ok, 1 bad input (or the result does not\n"
      "re-measure as the requested continuity), 2 usage, 3 internal error.");
  cmd->add_option("input", o->input, "Input patch network (.bpt)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", o->output, "Output patch network (.bpt)")->required();
  cmd->add_option("--continuity", o->continuity, "C0, G1 (default) or C1")
      ->check(CLI::IsMember({"C0", "G1", "C1"}));
  cmd->add_option("--tolerance", o->tolerance,
                  "Boundary edges whose control points are within this distance are one edge "
                  "and are stitched (default 1e-6 of the control box diagonal)")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([o, &exitCode]() {
    Result<std::vector<surfaces::BezierSurface>> patches = io::ReadBpt(o->input);
    if (!patches.ok()) {
      exitCode = ReportError(patches.error());
      return;
    }
    double tol = o->tolerance;
    if (tol < 0) {
      kernel::AABB box;
      for (const auto& p : *patches) box.Extend(p.ControlBox());
      const kernel::Vec3 size = box.Size();
      const double m = std::max({size.x, size.y, size.z});
      tol = m > 0 ? 1e-6 * m * glm::length(size / m) : 0.0;  // the diagonal, without overflow
    }
    Result<LoadedNetwork> loaded = LoadNetwork(o->input, {.matchTolerance = tol});
    if (!loaded.ok()) {
      exitCode = ReportError(loaded.error());
      return;
    }
    const PatchNetwork& net = *loaded->network;
    const Continuity target = o->continuity == "C0"   ? Continuity::kC0
                              : o->continuity == "C1" ? Continuity::kC1
                                                      : Continuity::kG1;
    Result<surfaces::StitchResult> stitched = surfaces::Stitch(net, {.target = target});
    if (!stitched.ok()) {
      exitCode =
          ReportError(Error(stitched.error().code(), o->input + ": " + stitched.error().message()));
      return;
    }
    const surfaces::StitchResult& s = *stitched;
    std::printf("file:           %s (%zu patches, %zu shared edges within %.3g)\n",
                o->input.c_str(), net.Patches().size(), net.SharedEdges().size(), tol);
    std::printf("target:         %s\n", o->continuity.c_str());
    std::printf("moved:          %zu points, largest %.6g, sum of squares %.6g\n", s.moves.size(),
                s.maxMove, s.sumSquaredMoves);
    std::printf("residual:       %.3g (after %d solver iterations)\n", s.residual, s.iterations);
    for (const surfaces::PointMove& m : s.moves) {
      const int nv = net.Patches()[m.patch].NumV();
      std::printf("  patch %d point %d (i %d, j %d): moved %.6g\n", m.patch, m.index, m.index / nv,
                  m.index % nv, m.distance);
    }
    std::vector<surfaces::BezierSurface> out;
    for (const surfaces::BSplineSurface& p : s.patches) {
      Result<surfaces::BezierSurface> b =
          surfaces::BezierSurface::Create(p.DegreeU(), p.DegreeV(), p.ControlPoints());
      if (!b.ok()) {
        exitCode = ReportError(Error(ErrorCode::kInternal, b.error().message()));
        return;
      }
      out.push_back(std::move(b).value());
    }
    // Re-measure the repaired network with the repaired topology (the same shared edges).
    std::vector<surfaces::SharedEdge> edges = net.SharedEdges();
    Result<PatchNetwork> repaired = PatchNetwork::CreateWithEdges(s.patches, edges);
    Result<surfaces::ContinuityReport> report =
        repaired.ok() ? surfaces::MeasureContinuity(*repaired)
                      : Result<surfaces::ContinuityReport>(repaired.error());
    if (!report.ok()) {
      exitCode = ReportError(Error(ErrorCode::kInternal, report.error().message()));
      return;
    }
    PrintSummary("after repair:  ", *report);
    Status written = io::WriteBpt(o->output, out);
    if (!written.ok()) {
      exitCode = ReportError(written.error());
      return;
    }
    std::printf("wrote:          %s\n", o->output.c_str());
    exitCode = kExitOk;
    for (const surfaces::EdgeContinuity& e : report->edges) {
      if (static_cast<int>(e.level) >= static_cast<int>(target)) continue;
      // Zero cross derivatives all along: the conditions collapsed the rows, which is what
      // the constant-ratio conditions force around a vertex of three or five patches.
      const char* why = e.ratioMax == 0.0
                            ? "; the conditions collapsed the cross-boundary rows (no ratio "
                              "meets them around a vertex of three or five patches)"
                            : "";
      std::fprintf(stderr,
                   "%s: %s / %s is %s after the repair, not %s (gap %.3g, angle %.3g deg, "
                   "cross %.3g)%s\n",
                   o->output.c_str(), e.edge.a.ToString().c_str(), e.edge.b.ToString().c_str(),
                   surfaces::ToString(e.level), o->continuity.c_str(), e.gap.value,
                   e.angleDegrees.value, e.crossMismatchRelative.value, why);
      exitCode = kExitBadInput;
    }
  });
}

}  // namespace coons::app
