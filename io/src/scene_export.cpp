#include "coons/io/scene_export.h"

#include <cstdlib>
#include <variant>

namespace coons::io {
namespace {

// The name of a top-level object: the material of the first colour node down the chain of
// single children, else the first operation or primitive below the transforms, colours and
// one-operand unions, with the statement's line.
std::string ObjectName(const csg::NodePtr& node, const SceneSettings& settings) {
  csg::NodePtr n = node;
  while (n) {
    if (const auto* c = std::get_if<csg::ColorNode>(&n->kind());
        c && c->material && *c->material < settings.materials.size() &&
        !settings.materials[*c->material].name.empty())
      return settings.materials[*c->material].name;
    const auto* boolean = std::get_if<csg::BooleanNode>(&n->kind());
    const bool passThrough = std::holds_alternative<csg::TransformNode>(n->kind()) ||
                             std::holds_alternative<csg::ColorNode>(n->kind()) ||
                             (boolean && boolean->op == csg::BooleanOp::kUnion);
    if (!passThrough || n->children().size() != 1) break;
    n = n->children()[0];
  }
  if (!n) return "object";
  // The statement's own line: equal subtrees are shared (interned), so a node below may carry
  // the line of its first occurrence.
  std::string name = n->Name();
  const int line = node->loc().line > 0 ? node->loc().line : n->loc().line;
  if (line > 0) name += "_" + std::to_string(line);
  return name;
}

}  // namespace

SceneObjects FindSceneObjects(const csg::NodePtr& root, const std::vector<csg::SourceInfo>& sources,
                              const SceneSettings& settings) {
  SceneObjects out;
  const auto* top = root ? std::get_if<csg::BooleanNode>(&root->kind()) : nullptr;
  if (!top || top->op != csg::BooleanOp::kUnion || top->children.size() < 2) {
    out.names = {ObjectName(root, settings)};
    out.sourceObjects.assign(sources.size(), 0);
    return out;
  }
  for (const csg::NodePtr& child : top->children) out.names.push_back(ObjectName(child, settings));
  for (const csg::SourceInfo& s : sources) {
    std::uint32_t object = 0;
    if (s.nodePath.size() > 1 && s.nodePath[1].size() > 1 && s.nodePath[1][0] == '[') {
      const std::uint32_t i =
          static_cast<std::uint32_t>(std::strtoul(s.nodePath[1].c_str() + 1, nullptr, 10));
      if (i < top->children.size()) object = i;
    }
    out.sourceObjects.push_back(object);
  }
  return out;
}

}  // namespace coons::io
