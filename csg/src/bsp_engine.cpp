// The BSP boolean engine: solids are plain double meshes combined by BspBoolean.
#include "bsp_boolean.h"
#include "coons/csg/boolean_engine.h"
#include "coons/kernel/mesh_checks.h"
#include "progress_reporter.h"

namespace coons::csg {
namespace {

class MeshSolid final : public Solid {
 public:
  explicit MeshSolid(kernel::Mesh mesh) : mesh_(std::move(mesh)) {}
  std::size_t TriangleCount() const override { return mesh_.TriangleCount(); }
  const kernel::Mesh& mesh() const { return mesh_; }

 private:
  kernel::Mesh mesh_;
};

const kernel::Mesh& MeshOf(const SolidPtr& s) { return static_cast<const MeshSolid&>(*s).mesh(); }

class BspEngine final : public BooleanEngine {
 public:
  BspEngine() {
    // More split candidates: shallower trees and fewer cuts for the same result.
    options_.splitCandidates = 8;
  }
  std::string Name() const override { return "bsp"; }
  using BooleanEngine::Boolean;

  Result<SolidPtr> FromMesh(const kernel::Mesh& mesh) override {
    if (!kernel::IsClosed(mesh)) return MakeError(ErrorCode::kGeometry, "operand is not closed");
    return SolidPtr(std::make_shared<const MeshSolid>(mesh));
  }

  // Progress: one item per operand after the first, all alike (a left fold).
  Result<SolidPtr> Boolean(BooleanOp op, const std::vector<SolidPtr>& operands,
                           const ProgressCallback& progress) override {
    if (operands.empty()) return SolidPtr(std::make_shared<const MeshSolid>(kernel::Mesh{}));
    detail::ProgressReporter reporter(progress);
    const detail::ProgressRange range(reporter);
    const std::size_t total = operands.size() - 1;
    kernel::Mesh acc = MeshOf(operands[0]);
    for (std::size_t i = 1; i < operands.size(); ++i) {
      range.Task(ToString(op), i - 1, total, static_cast<double>(i - 1) / total);
      const kernel::Mesh& b = MeshOf(operands[i]);
      if (b.Empty()) {
        if (op == BooleanOp::kIntersection) acc = kernel::Mesh{};
        continue;
      }
      if (acc.Empty()) {
        if (op == BooleanOp::kUnion) acc = b;
        continue;
      }
      COONS_ASSIGN_OR_RETURN(acc, BspBoolean(acc, b, op, options_));
    }
    range.Task(ToString(op), total, total, 1.0);
    return SolidPtr(std::make_shared<const MeshSolid>(std::move(acc)));
  }

  Result<SolidPtr> Transform(const SolidPtr& solid, const kernel::Transform& xf) override {
    if (!xf.IsFinite() || !xf.Inverse())
      return MakeError(ErrorCode::kInvalidArgument, "transform is singular or not finite");
    return SolidPtr(std::make_shared<const MeshSolid>(MeshOf(solid).Transformed(xf)));
  }

  Result<kernel::Mesh> ToMesh(const SolidPtr& solid) override { return MeshOf(solid); }

 private:
  BspBooleanOptions options_;
};

}  // namespace

std::unique_ptr<BooleanEngine> MakeBspEngine() { return std::make_unique<BspEngine>(); }

}  // namespace coons::csg
