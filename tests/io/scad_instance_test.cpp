// The instance tree of the scene language: interning, the .csg dump, conversion to the CSG tree
// (modifiers, unsupported modules), and constant stack on deep trees.
#include <gtest/gtest.h>
#include <pthread.h>

#include <algorithm>
#include <functional>
#include <string>

#include "coons/csg/evaluate.h"
#include "coons/kernel/mesh_measures.h"
#include "scad/instance.h"

namespace coons::io::scad {
namespace {

FileLoc At(int line, int col = 1) { return FileLoc{"t.scad", line, col}; }

InstancePtr Cube(InstanceBuilder& b, double s, int line = 1) {
  Instance i;
  i.name = "cube";
  i.dumpArgs = "size = [" + std::to_string(static_cast<int>(s)) + ", " +
               std::to_string(static_cast<int>(s)) + ", " + std::to_string(static_cast<int>(s)) +
               "], center = false";
  i.loc = At(line);
  tessellate::CubeSpec spec;
  spec.size = kernel::Vec3(s);
  i.geometry = spec;
  return b.Make(std::move(i));
}

InstancePtr Translate(InstanceBuilder& b, const kernel::Vec3& t, std::vector<InstancePtr> kids,
                      const std::string& text) {
  Instance i;
  i.name = "multmatrix";
  i.dumpArgs = text;
  i.loc = At(2);
  i.children = std::move(kids);
  i.geometry = csg::TransformNode{kernel::Transform::Translate(t), {}};
  return b.Make(std::move(i));
}

InstancePtr Boolean(InstanceBuilder& b, const char* name, csg::BooleanOp op,
                    std::vector<InstancePtr> kids) {
  Instance i;
  i.name = name;
  i.loc = At(3);
  i.children = std::move(kids);
  i.geometry = csg::BooleanNode{op, {}};
  return b.Make(std::move(i));
}

double VolumeOf(const InstancePtr& root) {
  auto node = ToCsg(root);
  EXPECT_TRUE(node.ok()) << node.error().ToString();
  if (!node.ok()) return -1;
  auto model = csg::Evaluate(*node);
  EXPECT_TRUE(model.ok()) << model.error().ToString();
  return model.ok() ? kernel::SignedVolume(model->mesh) : -1;
}

TEST(ScadInstance, EqualInstancesAreOneObject) {
  InstanceBuilder b;
  InstancePtr a = Cube(b, 2, 1);
  InstancePtr c = Cube(b, 2, 7);  // another place, same instance
  EXPECT_EQ(a.get(), c.get());
  EXPECT_EQ(a->loc.line, 1);  // the first one's location is kept
  InstancePtr t1 = Translate(b, {1, 0, 0}, {a}, "x");
  InstancePtr t2 = Translate(b, {1, 0, 0}, {c}, "x");
  EXPECT_EQ(t1.get(), t2.get());
  EXPECT_NE(Cube(b, 3).get(), a.get());
  // Same text, other geometry (the dump rounds to 6 digits): not the same instance.
  Instance rounded = *a;
  std::get<tessellate::CubeSpec>(*rounded.geometry).size = kernel::Vec3(2.0000001);
  EXPECT_NE(b.Make(rounded).get(), a.get());
  // Children compare by identity and order.
  InstancePtr three = Cube(b, 3);
  EXPECT_EQ(b.Group({a, three}, At(4)).get(), b.Group({c, three}, At(5)).get());
  EXPECT_NE(b.Group({a, three}, At(4)).get(), b.Group({three, a}, At(4)).get());
  // Modifiers make another instance; adding none returns the same.
  InstancePtr hl = b.WithModifiers(a, Modifiers{false, true});
  EXPECT_NE(hl.get(), a.get());
  EXPECT_TRUE(hl->modifiers.highlight);
  EXPECT_EQ(b.WithModifiers(hl, Modifiers{false, true}).get(), hl.get());
}

TEST(ScadInstance, RepeatedSubtreesAreShared) {
  // 100 x 100 pegs from 10 distinct subtrees: the pegs are shared, only the placements differ.
  InstanceBuilder b;
  std::vector<InstancePtr> top;
  for (int i = 0; i < 100; ++i)
    for (int k = 0; k < 100; ++k) {
      InstancePtr peg = b.Group({Cube(b, 1 + k % 10)}, At(1));
      top.push_back(Translate(b, {double(i), double(k), 0}, {peg},
                              std::to_string(i) + "," + std::to_string(k)));
    }
  EXPECT_EQ(top[0]->children[0].get(), top[10]->children[0].get());
  EXPECT_EQ(top[3]->children[0].get(), top[503]->children[0].get());
  EXPECT_NE(top[0]->children[0].get(), top[1]->children[0].get());
  InstancePtr root = b.Group(top, At(1));
  auto node = ToCsg(root);
  ASSERT_TRUE(node.ok());
  // Shared instances become shared nodes.
  const auto& kids = (*node)->children();
  ASSERT_EQ(kids.size(), 10000u);
  EXPECT_EQ(kids[0]->children()[0].get(), kids[10]->children()[0].get());
}

TEST(ScadInstance, DumpIsOpenScadCsgText) {
  InstanceBuilder b;
  InstancePtr cube = Cube(b, 2);
  InstancePtr t =
      Translate(b, {1, 0, 0}, {cube}, "[[1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]");
  InstancePtr diff = Boolean(b, "difference", csg::BooleanOp::kDifference,
                             {cube, b.WithModifiers(t, Modifiers{true, true})});
  InstancePtr empty = b.Group({}, At(9));
  InstancePtr root = b.Group({diff, empty, b.WithModifiers(cube, Modifiers{false, true})}, At(1));
  // The root group's children at the top level; tabs; modifiers before the indentation;
  // "group();" for an empty one.
  EXPECT_EQ(DumpCsg(root),
            "difference() {\n"
            "\tcube(size = [2, 2, 2], center = false);\n"
            "%#\tmultmatrix([[1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) {\n"
            "\t\tcube(size = [2, 2, 2], center = false);\n"
            "\t}\n"
            "}\n"
            "group();\n"
            "#cube(size = [2, 2, 2], center = false);\n");
  // A root that is not the implicit group is printed itself.
  EXPECT_EQ(DumpCsg(cube), "cube(size = [2, 2, 2], center = false);\n");
  EXPECT_EQ(DumpCsg(b.Group({}, At(1))), "");
}

TEST(ScadInstance, ToCsgVolumes) {
  InstanceBuilder b;
  InstancePtr c2 = Cube(b, 2), c3 = Cube(b, 3);
  // 3^3 minus the part of the 2-cube moved by (2, 0, 0) that overlaps: [2,3]x[0,2]x[0,2] = 4.
  InstancePtr diff = Boolean(b, "difference", csg::BooleanOp::kDifference,
                             {c3, Translate(b, {2, 0, 0}, {c2}, "t")});
  EXPECT_NEAR(VolumeOf(b.Group({diff}, At(1))), 27.0 - 4.0, 1e-9);
  // A group is the union of its children: 27 + 8 - overlap 8.
  EXPECT_NEAR(VolumeOf(b.Group({c3, c2}, At(1))), 27.0, 1e-9);
}

TEST(ScadInstance, BackgroundIsLeftOutHighlightKept) {
  InstanceBuilder b;
  InstancePtr c2 = Cube(b, 2);
  InstancePtr far = Translate(b, {10, 0, 0}, {Cube(b, 3)}, "far");
  EXPECT_NEAR(VolumeOf(b.Group({c2, b.WithModifiers(far, Modifiers{true, false})}, At(1))), 8.0,
              1e-9);
  EXPECT_NEAR(VolumeOf(b.Group({c2, b.WithModifiers(far, Modifiers{false, true})}, At(1))),
              8.0 + 27.0, 1e-9);
  // A background operand of a difference subtracts nothing.
  InstancePtr hole = b.WithModifiers(Cube(b, 1), Modifiers{true, false});
  EXPECT_NEAR(VolumeOf(Boolean(b, "difference", csg::BooleanOp::kDifference, {c2, hole})), 8.0,
              1e-9);
  // A background root is empty.
  auto node = ToCsg(b.WithModifiers(c2, Modifiers{true, false}));
  ASSERT_TRUE(node.ok());
  EXPECT_TRUE((*node)->children().empty());
}

TEST(ScadInstance, UnsupportedGivesItsLocatedError) {
  InstanceBuilder b;
  Instance ext;
  ext.name = "roof";
  ext.dumpArgs = "height = 10";
  ext.loc = At(4, 3);
  ext.unsupported = MakeError(ErrorCode::kUnsupported, "roof is not supported yet").At(ext.loc);
  InstancePtr e = b.Make(std::move(ext));
  auto node = ToCsg(b.Group({Cube(b, 1), Translate(b, {1, 1, 1}, {e}, "t")}, At(1)));
  ASSERT_FALSE(node.ok());
  EXPECT_EQ(node.error().code(), ErrorCode::kUnsupported);
  EXPECT_EQ(node.error().ToString(), "t.scad:4:3: roof is not supported yet");
  // Under % it is not part of the geometry, so nothing fails.
  EXPECT_TRUE(ToCsg(b.Group({Cube(b, 1), b.WithModifiers(e, Modifiers{true, false})}, At(1))).ok());
  // The dump keeps it.
  EXPECT_EQ(DumpCsg(e), "roof(height = 10);\n");
}

// Runs `body` on a thread with a 256 KB stack: deep recursion there would crash the test.
void OnSmallStack(const std::function<void()>& body) {
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstacksize(&attr, 256 * 1024);
  pthread_t thread;
  auto run = [](void* arg) -> void* {
    (*static_cast<const std::function<void()>*>(arg))();
    return nullptr;
  };
  ASSERT_EQ(pthread_create(&thread, &attr, run, const_cast<std::function<void()>*>(&body)), 0);
  pthread_join(thread, nullptr);
  pthread_attr_destroy(&attr);
}

InstancePtr Chain(InstanceBuilder& b, int depth) {
  InstancePtr chain = Cube(b, 1);
  for (int i = 0; i < depth; ++i)
    chain = Translate(b, {0, 0, 0}, {chain}, "d" + std::to_string(i % 2));
  return chain;
}

TEST(ScadInstance, DeepChainUsesConstantStack) {
  // 100k nested multmatrix: converting and destroying the instance and CSG trees use no
  // recursion.
  constexpr int kDepth = 100000;
  std::size_t nodes = 0;
  OnSmallStack([&] {
    InstanceBuilder b;
    InstancePtr chain = Chain(b, kDepth);
    auto node = ToCsg(chain);
    ASSERT_TRUE(node.ok());
    nodes = csg::CountNodes(*node);
  });
  EXPECT_EQ(nodes, static_cast<std::size_t>(kDepth) + 1);
  // The instances outlive their builder and die with the last reference.
  OnSmallStack([&] {
    InstancePtr chain;
    {
      InstanceBuilder b;
      chain = Chain(b, kDepth);
    }
    chain.reset();
  });
}

TEST(ScadInstance, DeepDumpUsesConstantStack) {
  // The dump's indentation is quadratic in the depth, so a shallower chain, still far deeper
  // than a 256 KB stack allows recursing.
  constexpr int kDepth = 5000;
  std::string dump;
  OnSmallStack([&] {
    InstanceBuilder b;
    dump = DumpCsg(Chain(b, kDepth));
  });
  // kDepth opening lines, one leaf, kDepth closing ones; the leaf indented kDepth tabs.
  EXPECT_EQ(std::count(dump.begin(), dump.end(), '\n'), 2 * kDepth + 1);
  EXPECT_NE(dump.find("\n" + std::string(kDepth, '\t') + "cube("), std::string::npos);
  EXPECT_EQ(dump.substr(dump.size() - 5), "\t}\n}\n");
}

}  // namespace
}  // namespace coons::io::scad
