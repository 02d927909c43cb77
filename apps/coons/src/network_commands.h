#pragma once
// Patch networks in the CLI: `coons info x.bpt` and `coons info scene.scad` (network summary
// and continuity report) and `coons stitch` (stitch repair).

#include <CLI/CLI.hpp>
#include <string>

#include "coons/surfaces/continuity_report.h"
#include "model_loader.h"

namespace coons::app {

/// What `coons info` needs for a patch network.
struct NetworkInfoOptions {
  /// Control points of two boundary edges within this distance are one edge (0: exact).
  double matchTolerance = 0.0;
  surfaces::ContinuityOptions continuity;
};

/// True for inputs read as a patch network (.bpt).
bool IsPatchNetworkFile(const std::string& path);

/// Adds the network options of `coons info` (match and continuity tolerances, samples).
void AddNetworkInfoOptions(CLI::App* cmd, NetworkInfoOptions& options);

/// Prints the topology and continuity report of each patch network of a scene (after the
/// mesh's measures); returns the exit code.
int PrintSceneNetworks(const std::vector<SceneNetwork>& networks, const NetworkInfoOptions& o);

/// Prints the network summary and continuity report of `path`; returns the exit code.
int RunNetworkInfo(const std::string& path, const NetworkInfoOptions& options);

}  // namespace coons::app
