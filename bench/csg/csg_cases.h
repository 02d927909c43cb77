#pragma once
// The peer benchmark cases of ../shared/peers/cases.mjs (normative), rebuilt as Coons CSG trees.
// Each case says how its inputs were obtained ("route"), because identical input triangles are
// what makes the comparison with manifold-3d meaningful:
//   - "api":       built with the C++ modeling API (csg::Cube, Translate, Rotate), which
//                  produces the same doubles as manifold's cube().translate()/rotate().
//   - "exported":  manifold's own sphere meshes, written by peers/export-inputs.mjs as OBJ
//                  (float32 values, as manifold's getMesh() returns them), read with
//                  io::ReadObj and used as csg::FromMesh leaves.
//   - "uv-float32": tessellate::SphereMesh($fn = N) (OpenSCAD's UV sphere, the topology of
//                  cases.mjs uvSphere()), translated, then rounded to float32 exactly as
//                  manifold-bench.mjs rounds its input (it passes a Float32Array).

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "coons/csg/node.h"
#include "coons/kernel/result.h"

namespace coons::bench {

/// A case ready to evaluate: the tree, and the input solids' triangle counts.
struct BuiltCase {
  csg::NodePtr root;
  std::vector<std::size_t> inputTris;  ///< one per boolean operand, as manifold reports them
};

struct CsgCase {
  std::string name;
  std::string route;  ///< "api", "exported" or "uv-float32" (see above)
  nlohmann::ordered_json params;
  /// Exact volume and area where known (Menger sponge), else null.
  nlohmann::ordered_json exact;
  /// Builds the inputs (not timed). `inputsDir` holds export-inputs.mjs' OBJ files.
  std::function<Result<BuiltCase>(const std::string& inputsDir)> build;
};

/// All cases, in the order of manifold-bench.mjs.
std::vector<CsgCase> AllCases();

/// Swiss-cheese sphere centres from the LCG of cases.mjs.
std::vector<kernel::Vec3> SwissCheeseCentres(int count);

}  // namespace coons::bench
