#pragma once
// Private: painter's-algorithm geometry from the kernel's BSP tree.

#include <memory>

#include "coons/kernel/result.h"
#include "prepared.h"

namespace coons::render::detail {

/// The scene's triangles split by a BSP tree and listed back to front for the camera's eye
/// (drawing them in order without a depth test is correct even with cyclic overlap).
/// Normals and UVs of new vertices are interpolated in their original triangle.
/// Errors: those of kernel::BspTree::Build.
Result<std::shared_ptr<const PreparedData>> PainterData(const PreparedData& scene);

}  // namespace coons::render::detail
