// union, difference, intersection, group, render and color.
#include <algorithm>
#include <cmath>

#include "../color_names.h"
#include "module_support.h"
#include "module_tables.h"

namespace coons::io::scad {
namespace {

InstancePtr Boolean(ModuleCall& call, std::string name, csg::BooleanOp op) {
  BindModuleArgs(call, {});  // OpenSCAD warns about any argument
  return MakeInstance(call, std::move(name), "", csg::NodeKind(csg::BooleanNode{op, {}}));
}

Result<InstancePtr> Union(ModuleCall& call) {
  return Boolean(call, "union", csg::BooleanOp::kUnion);
}
Result<InstancePtr> Difference(ModuleCall& call) {
  return Boolean(call, "difference", csg::BooleanOp::kDifference);
}
Result<InstancePtr> Intersection(ModuleCall& call) {
  return Boolean(call, "intersection", csg::BooleanOp::kIntersection);
}

Result<InstancePtr> Group(ModuleCall& call) {
  BindModuleArgs(call, {});
  return MakeInstance(call, "group", "", std::nullopt);
}

Result<InstancePtr> Render(ModuleCall& call) {
  static constexpr std::string_view kParams[] = {"convexity"};
  ModuleArgs a = BindModuleArgs(call, kParams);
  const int convexity = a[0].IsNumber() ? ToInt(a[0]) : 1;
  // Coons evaluates every boolean exactly, so render() is the union of its children.
  return MakeInstance(call, "render", "convexity = " + std::to_string(convexity),
                      csg::NodeKind(csg::BooleanNode{csg::BooleanOp::kUnion, {}}));
}

// OpenSCAD's "%1$.1f".
std::string OneDecimal(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

Result<InstancePtr> Color(ModuleCall& call) {
  static constexpr std::string_view kParams[] = {"c", "alpha"};
  ModuleArgs a = BindModuleArgs(call, kParams);
  // OpenSCAD keeps colours in floats: the dump prints 128/255 as 0.501961.
  // The geometry keeps the doubles, as the flat reader did.
  float rgba[4] = {-1.0f, -1.0f, -1.0f, -1.0f};
  double exact[4] = {-1.0, -1.0, -1.0, -1.0};
  const Value& c = a[0];
  if (c.IsVector()) {
    const auto& vec = c.AsVector();
    for (std::size_t i = 0; i < 4; ++i) {
      exact[i] = i < vec.size() ? (vec[i].IsNumber() ? vec[i].AsNumber() : 0.0) : 1.0;
      rgba[i] = static_cast<float>(exact[i]);
      if (rgba[i] > 1 || rgba[i] < 0)
        Warn(call, "color() expects numbers between 0.0 and 1.0. Value of " + OneDecimal(rgba[i]) +
                       " is out of range");
    }
  } else if (c.IsString()) {
    if (std::optional<kernel::Vec4> named = LookupColor(c.AsString())) {
      for (int i = 0; i < 4; ++i) {
        exact[i] = (*named)[i];
        rgba[i] = static_cast<float>(exact[i]);
      }
    } else {
      Warn(call, "Unable to parse color \"" + c.AsString() + "\"");
    }
  }
  if (a[1].IsNumber()) {
    exact[3] = a[1].AsNumber();
    rgba[3] = static_cast<float>(exact[3]);
    if (rgba[3] < 0.0f || rgba[3] > 1.0f)
      Warn(call, "color() expects alpha between 0.0 and 1.0. Value of " + OneDecimal(rgba[3]) +
                     " is out of range");
  }
  std::string text = "[";
  for (int i = 0; i < 4; ++i) {
    if (i) text += ", ";
    AppendDumpNumber(text, rgba[i]);
  }
  text += ']';
  // No colour given (OpenSCAD's -1): the children keep theirs.
  if (!(rgba[0] >= 0.0f)) return MakeInstance(call, "color", std::move(text), std::nullopt);
  kernel::Vec4 colour(exact[0], exact[1], exact[2], exact[3] < 0.0 ? 1.0 : exact[3]);
  for (int i = 0; i < 4; ++i) colour[i] = std::clamp(colour[i], 0.0, 1.0);
  return MakeInstance(call, "color", std::move(text),
                      csg::NodeKind(csg::ColorNode{colour, {}, std::nullopt}));
}

constexpr BuiltinModule kCombining[] = {
    {"union", Union}, {"difference", Difference}, {"intersection", Intersection},
    {"group", Group}, {"render", Render},         {"color", Color},
};

}  // namespace

std::span<const BuiltinModule> CombiningModules() { return kCombining; }

}  // namespace coons::io::scad
