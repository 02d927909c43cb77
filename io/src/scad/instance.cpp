#include "instance.h"

#include <functional>
#include <utility>
#include <variant>

namespace coons::io::scad {
namespace {

// An instance tree is a DAG of shared_ptrs, and a 100k-deep chain would be destroyed one stack
// frame per level. Instances made by the builder are released by this deleter instead: a
// child whose last reference is ours gives up its own children first, so it dies as a leaf.
struct InstanceDeleter {
  void operator()(const Instance* p) const {
    // The builder allocated the instance as non-const, so taking its children is allowed.
    std::vector<InstancePtr> dying = std::move(const_cast<Instance*>(p)->children);
    delete p;
    while (!dying.empty()) {
      InstancePtr n = std::move(dying.back());
      dying.pop_back();
      if (n.use_count() == 1) {
        auto& kids = const_cast<Instance*>(n.get())->children;
        for (auto& k : kids) dying.push_back(std::move(k));
        kids.clear();
      }
    }
  }
};

std::size_t Mix(std::size_t h, std::size_t v) {
  return h ^ (v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2));
}

std::size_t HashOf(const Instance& i) {
  std::size_t h = std::hash<std::string>()(i.name);
  h = Mix(h, std::hash<std::string>()(i.dumpArgs));
  h = Mix(h, (i.modifiers.background ? 1u : 0u) | (i.modifiers.highlight ? 2u : 0u));
  for (const InstancePtr& c : i.children) h = Mix(h, std::hash<const void*>()(c.get()));
  return h;
}

// Geometry kinds are compared by their parameters (children are filled by ToCsg, so the
// instance's kinds have none). A dump prints numbers to 6 digits, so equal text is not enough.
bool SameGeometry(const std::optional<csg::NodeKind>& a, const std::optional<csg::NodeKind>& b) {
  if (a.has_value() != b.has_value()) return false;
  if (!a) return true;
  return csg::SameParameters(*a, *b);
}

bool SameInstance(const Instance& a, const Instance& b) {
  if (a.name != b.name || a.dumpArgs != b.dumpArgs || !(a.modifiers == b.modifiers)) return false;
  if (a.children.size() != b.children.size()) return false;
  for (std::size_t i = 0; i < a.children.size(); ++i)
    if (a.children[i].get() != b.children[i].get()) return false;
  if (a.unsupported.has_value() != b.unsupported.has_value()) return false;
  if (a.unsupported && a.unsupported->message() != b.unsupported->message()) return false;
  return SameGeometry(a.geometry, b.geometry);
}

}  // namespace

InstancePtr InstanceBuilder::Make(Instance instance) {
  const std::size_t h = HashOf(instance);
  auto [first, last] = interned_.equal_range(h);
  for (auto it = first; it != last; ++it)
    if (SameInstance(*it->second, instance)) return it->second;
  InstancePtr made(new Instance(std::move(instance)), InstanceDeleter{});
  interned_.emplace(h, made);
  return made;
}

InstancePtr InstanceBuilder::Group(std::vector<InstancePtr> children, FileLoc loc) {
  Instance g;
  g.name = "group";
  g.loc = std::move(loc);
  g.children = std::move(children);
  return Make(std::move(g));
}

InstancePtr InstanceBuilder::Intersection(std::vector<InstancePtr> children, FileLoc loc) {
  Instance g;
  g.name = "intersection";
  g.loc = std::move(loc);
  g.children = std::move(children);
  g.geometry = csg::BooleanNode{csg::BooleanOp::kIntersection, {}};
  return Make(std::move(g));
}

InstancePtr InstanceBuilder::WithModifiers(const InstancePtr& instance, Modifiers modifiers) {
  Modifiers m = instance->modifiers;
  m.background |= modifiers.background;
  m.highlight |= modifiers.highlight;
  if (m == instance->modifiers) return instance;
  Instance copy = *instance;
  copy.modifiers = m;
  return Make(std::move(copy));
}

Result<csg::NodePtr> ToCsg(const InstancePtr& root) {
  if (!root) return csg::Union({});
  // Memoized postorder on an explicit stack; a background (%) subtree maps to null and is left
  // out of its parent.
  std::unordered_map<const Instance*, csg::NodePtr> memo;
  std::vector<std::pair<const Instance*, bool>> pending{{root.get(), false}};
  while (!pending.empty()) {
    auto [inst, childrenDone] = pending.back();
    if (memo.count(inst)) {
      pending.pop_back();
      continue;
    }
    if (inst->modifiers.background) {
      pending.pop_back();
      memo.emplace(inst, nullptr);
      continue;
    }
    if (!childrenDone) {
      if (inst->unsupported) return *inst->unsupported;
      pending.back().second = true;
      for (auto it = inst->children.rbegin(); it != inst->children.rend(); ++it)
        if (*it && !memo.count(it->get())) pending.emplace_back(it->get(), false);
      continue;
    }
    pending.pop_back();
    std::vector<csg::NodePtr> kids;
    kids.reserve(inst->children.size());
    for (const InstancePtr& c : inst->children)
      if (c)
        if (const csg::NodePtr& n = memo.at(c.get())) kids.push_back(n);
    csg::NodePtr node;
    if (!inst->geometry) {
      node = csg::Union(std::move(kids), inst->loc);
    } else {
      csg::NodeKind kind = *inst->geometry;
      if (std::vector<csg::NodePtr>* slot = csg::MutableChildren(kind)) *slot = std::move(kids);
      node = csg::MakeNode(std::move(kind), inst->loc);
    }
    memo.emplace(inst, std::move(node));
  }
  csg::NodePtr top = memo.at(root.get());
  if (!top) return csg::Union({}, root->loc);
  return top;
}

namespace {

std::size_t LineSize(const Instance& inst, std::size_t depth) {
  return inst.modifiers.background + inst.modifiers.highlight + depth + inst.name.size() +
         inst.dumpArgs.size() + 4;
}

void AppendLine(std::string& out, const Instance& inst, std::size_t depth) {
  if (inst.modifiers.background) out += '%';
  if (inst.modifiers.highlight) out += '#';
  out.append(depth, '\t');
  out += inst.name;
  out += '(';
  out += inst.dumpArgs;
  out += inst.children.empty() ? ");\n" : ") {\n";
}

// Visits the dump's lines in order: open(inst, depth) for each instance, close(depth) after
// the children of one that has some. An explicit stack: constant call depth.
template <typename Open, typename Close>
void WalkDump(const InstancePtr& root, Open open, Close close) {
  // Entries are (instance, depth) to open, or (nullptr, depth) to close a block.
  std::vector<std::pair<const Instance*, std::size_t>> pending;
  auto pushChildren = [&](const Instance& inst, std::size_t depth) {
    for (auto it = inst.children.rbegin(); it != inst.children.rend(); ++it)
      if (*it) pending.emplace_back(it->get(), depth);
  };
  // OpenSCAD writes the root group's children at the top level.
  if (root->name == "group" && !root->geometry && root->modifiers == Modifiers{})
    pushChildren(*root, 0);
  else
    pending.emplace_back(root.get(), 0);
  while (!pending.empty()) {
    auto [inst, depth] = pending.back();
    pending.pop_back();
    if (!inst) {
      close(depth);
      continue;
    }
    open(*inst, depth);
    if (inst->children.empty()) continue;
    pending.emplace_back(nullptr, depth);
    pushChildren(*inst, depth + 1);
  }
}

}  // namespace

std::string DumpCsg(const InstancePtr& root) {
  std::string out;
  if (!root) return out;
  // Sized first, so that the text is written once (a dump can be tens of megabytes).
  std::size_t size = 0;
  WalkDump(
      root, [&](const Instance& inst, std::size_t depth) { size += LineSize(inst, depth); },
      [&](std::size_t depth) { size += depth + 2; });
  out.reserve(size);
  WalkDump(
      root, [&](const Instance& inst, std::size_t depth) { AppendLine(out, inst, depth); },
      [&](std::size_t depth) {
        out.append(depth, '\t');
        out += "}\n";
      });
  return out;
}

}  // namespace coons::io::scad
