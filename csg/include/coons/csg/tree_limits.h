#pragma once
// Limits that keep a CSG tree from crashing the program or exhausting memory: how deep it may
// nest, and how many triangles its leaves may tessellate to. Evaluate checks both before it
// builds anything.

#include <cstddef>
#include <cstdint>

#include "coons/csg/node.h"
#include "coons/kernel/result.h"

namespace coons::csg {

/// The deepest tree Evaluate accepts: no node may have more than kMaxTreeDepth ancestors (a
/// lone leaf has depth 0; the scene reader's top-level statements have depth 1, so a scene
/// nested kMaxTreeDepth levels deep is accepted). Evaluation recurses once per level, so deep
/// trees are evaluated on a thread with a kernel::kLargeStackBytes stack (512 MiB of address
/// space). The frames of one level (GCC 12 -fstack-usage, Debug build with AddressSanitizer
/// and UBSan, the largest of all builds) add up to about 9 KB for an evaluated node, 6 KB for
/// a parsed statement and 8 KB for a parsed bracket: 10000 levels stay under 100 MB, a wide
/// margin for the engine below the deepest level.
/// Building, destroying, hashing, comparing, counting and dumping trees use constant stack at
/// any depth.
inline constexpr std::size_t kMaxTreeDepth = 10000;

/// Default bound on the triangles of a tree's leaves (EvaluateOptions::maxTriangles).
inline constexpr std::uint64_t kDefaultMaxTriangles = 20'000'000;

/// The most ancestors any node of the tree has (0 for a lone leaf or an empty tree). Constant
/// stack; linear in the number of distinct nodes.
std::size_t TreeDepth(const NodePtr& root);

/// Triangles the leaves of the tree tessellate to, summed over every occurrence of a leaf
/// (a subtree used twice counts twice), computed from their parameters without building any
/// mesh: exact for cube, sphere, cylinder, torus and meshes, an upper bound for polyhedra.
/// Saturates at UINT64_MAX. Leaves with invalid parameters count 0 (Evaluate reports them).
/// Precondition: TreeDepth(root) <= kMaxTreeDepth is not needed (constant stack).
std::uint64_t EstimateTriangles(const NodePtr& root);

/// Checks the limits, in this order:
/// - depth: kInvalidArgument "CSG tree nesting deeper than 10000 levels (a union at depth
///   10001)", located at the first node past the limit (when it has a location);
/// - one leaf over `maxTriangles`: kLimitExceeded naming the leaf, its parameters and its
///   triangle count, e.g. "sphere with 100000 fragments ($fn=100000) would have 9999999996
///   triangles, over the limit of 20000000", located at the leaf, with its node path;
/// - all leaves together over `maxTriangles`: kLimitExceeded "the tree's leaves would have
///   N triangles in all, over the limit of M", located at the root.
/// `maxTriangles` 0 disables the triangle checks.
Status CheckTreeLimits(const NodePtr& root, std::uint64_t maxTriangles);

}  // namespace coons::csg
