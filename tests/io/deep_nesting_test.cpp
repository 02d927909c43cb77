// Deeply nested scenes: accepted up to io::kMaxNestingDepth levels (and evaluated), a located
// parse error past it, never a stack overflow. These run under AddressSanitizer too.
#include <gtest/gtest.h>
#include <pthread.h>
#include <sys/mman.h>

#include <cstring>
#include <functional>
#include <iostream>
#include <string>

#include "coons/csg/evaluate.h"
#include "coons/csg/tree_limits.h"
#include "coons/io/scene_reader.h"
#include "coons/kernel/mesh_measures.h"

namespace coons::io {
namespace {

// `unions` nested `union() {` lines, then `inner` on its own line, then the closing braces:
// `inner` is a statement at nesting level unions + 1, on line unions + 1, column 1.
std::string NestedUnions(std::size_t unions, const std::string& inner = "cube(2);") {
  std::string text;
  for (std::size_t i = 0; i < unions; ++i) text += "union() {\n";
  text += inner + "\n";
  for (std::size_t i = 0; i < unions; ++i) text += "}\n";
  return text;
}

std::string Repeat(const std::string& s, std::size_t n) {
  std::string out;
  for (std::size_t i = 0; i < n; ++i) out += s;
  return out;
}

void ExpectTooDeep(const Result<Scene>& scene, int line, int column) {
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(scene.error().code(), ErrorCode::kParse);
  EXPECT_EQ(scene.error().ToString(), "deep.csg:" + std::to_string(line) + ":" +
                                          std::to_string(column) + ": nesting deeper than " +
                                          std::to_string(kMaxNestingDepth) + " levels");
}

TEST(DeepNesting, StatementsAtTheLimitParseAndEvaluate) {
  auto scene = ParseScene(NestedUnions(kMaxNestingDepth - 1), "deep.csg");
  ASSERT_TRUE(scene.ok()) << scene.error().ToString();
  // The implicit top-level union, kMaxNestingDepth - 1 unions, and the cube at the bottom.
  EXPECT_EQ(csg::TreeDepth(scene->root), kMaxNestingDepth);
  auto model = csg::Evaluate(scene->root);
  ASSERT_TRUE(model.ok()) << model.error().ToString();
  EXPECT_DOUBLE_EQ(kernel::SignedVolume(model->mesh), 8.0);
}

TEST(DeepNesting, StatementsPastTheLimitAreALocatedError) {
  // The cube is the statement at level kMaxNestingDepth + 1.
  ExpectTooDeep(ParseScene(NestedUnions(kMaxNestingDepth), "deep.csg"),
                static_cast<int>(kMaxNestingDepth) + 1, 1);
  // Bare blocks nest too.
  ExpectTooDeep(
      ParseScene(Repeat("{", kMaxNestingDepth + 1) + Repeat("}", kMaxNestingDepth + 1), "deep.csg"),
      1, static_cast<int>(kMaxNestingDepth) + 1);
}

TEST(DeepNesting, TheIssuesHundredThousandUnionsAreAnError) {
  // Used to overflow the stack (SIGSEGV) in the reader.
  ExpectTooDeep(ParseScene(NestedUnions(100000), "deep.csg"),
                static_cast<int>(kMaxNestingDepth) + 1, 1);
  // Unclosed, as a truncated file would be.
  ExpectTooDeep(ParseScene(Repeat("union() {\n", 100000), "deep.csg"),
                static_cast<int>(kMaxNestingDepth) + 1, 1);
  // A chain of calls without braces: translate() translate() ... cube();
  ExpectTooDeep(
      ParseScene(Repeat("translate([1, 0, 0]) ", kMaxNestingDepth + 10) + "cube();", "deep.csg"), 1,
      static_cast<int>(kMaxNestingDepth) * 21 + 1);
}

TEST(DeepNesting, ExpressionsNestUpToTheLimitTooWithinAStatement) {
  // cube(size = ((...(2)...))): the argument is expression level 1, each parenthesis one
  // more.
  const std::size_t parens = kMaxNestingDepth - 1;
  auto scene = ParseScene("cube(size = " + Repeat("(", parens) + "2" + Repeat(")", parens) + ");",
                          "deep.csg");
  ASSERT_TRUE(scene.ok()) << scene.error().ToString();
  auto model = csg::Evaluate(scene->root);
  ASSERT_TRUE(model.ok()) << model.error().ToString();
  EXPECT_DOUBLE_EQ(kernel::SignedVolume(model->mesh), 8.0);
  // One more parenthesis: what follows the last '(' is past the limit ("cube(size = " is 12
  // columns).
  ExpectTooDeep(
      ParseScene("cube(size = " + Repeat("(", parens + 1) + "2" + Repeat(")", parens + 1) + ");",
                 "deep.csg"),
      1, static_cast<int>(12 + parens + 1 + 1));
  // The deepest statement may have arguments nested as deep.
  auto both = ParseScene(NestedUnions(kMaxNestingDepth - 1, "cube(size = " + Repeat("(", parens) +
                                                                "2" + Repeat(")", parens) + ");"),
                         "deep.csg");
  ASSERT_TRUE(both.ok()) << both.error().ToString();
}

TEST(DeepNesting, VectorsAndUnaryOperatorsNestToo) {
  // An even number of minus signs: cube(- - ... - 2) is cube(2).
  const std::size_t minus = kMaxNestingDepth - 2;
  static_assert(kMaxNestingDepth % 2 == 0);
  auto scene = ParseScene("cube(" + Repeat("-", minus) + "2);", "deep.csg");
  ASSERT_TRUE(scene.ok()) << scene.error().ToString();
  EXPECT_DOUBLE_EQ(kernel::SignedVolume(csg::Evaluate(scene->root)->mesh), 8.0);
  // The argument is level 1 and the k-th minus level k + 1: the minus at kMaxNestingDepth
  // (column 5 + kMaxNestingDepth) is past the limit.
  ExpectTooDeep(ParseScene("cube(" + Repeat("-", minus + 2) + "2);", "deep.csg"), 1,
                static_cast<int>(5 + kMaxNestingDepth));
  // Nested vectors under the limit are parsed and evaluated (the value is no cube size, which
  // OpenSCAD warns about or refuses), past it they are a nesting error.
  auto vectors = ParseScene(
      "cube(" + Repeat("[", kMaxNestingDepth - 1) + "1" + Repeat("]", kMaxNestingDepth - 1) + ");",
      "deep.csg");
  if (!vectors.ok()) {
    EXPECT_NE(vectors.error().message().find("cube size"), std::string::npos)
        << vectors.error().ToString();
  }
  ExpectTooDeep(
      ParseScene("cube(" + Repeat("[", 100000) + "1" + Repeat("]", 100000) + ");", "deep.csg"), 1,
      static_cast<int>(5 + kMaxNestingDepth + 1));
}

// Peak stack use of `work`, run on a thread whose 64 MiB stack is painted first: the bytes
// below the highest address that were overwritten. The scan reads memory that no object
// owns, so it is not instrumented.
struct StackProbe {
  static constexpr std::size_t kSize = 64u << 20;
  static constexpr unsigned char kPaint = 0xA5;

  static std::size_t Peak(const std::function<void()>& work) {
    void* stack =
        ::mmap(nullptr, kSize, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (stack == MAP_FAILED) return 0;
    std::memset(stack, kPaint, kSize);
    pthread_attr_t attr;
    pthread_attr_init(&attr);
    pthread_attr_setstack(&attr, stack, kSize);
    pthread_t thread;
    auto run = [](void* w) -> void* {
      (*static_cast<const std::function<void()>*>(w))();
      return nullptr;
    };
    std::size_t peak = 0;
    if (pthread_create(&thread, &attr, run, const_cast<std::function<void()>*>(&work)) == 0) {
      pthread_join(thread, nullptr);
      peak = kSize - Untouched(static_cast<const unsigned char*>(stack));
    }
    pthread_attr_destroy(&attr);
    ::munmap(stack, kSize);
    return peak;
  }
  __attribute__((no_sanitize("address"))) static std::size_t Untouched(const unsigned char* p) {
    std::size_t n = 0;
    while (n < kSize && p[n] == kPaint) ++n;
    return n;
  }
};

TEST(DeepNesting, DeepScenesDoNotRecurseOnTheCallersStack) {
  // Parsing and evaluating kMaxNestingDepth levels recurse on a helper thread with a stack
  // sized for the limit (kernel::RunWithLargeStack): the caller's own stack stays small
  // however deep the scene, so a thread with a 1 MiB stack can read and evaluate it (the
  // recursion itself needs several MB in an optimized build, up to ~100 MB in a Debug build
  // with sanitizers).
  const std::string deep = NestedUnions(kMaxNestingDepth - 1);
  std::size_t cubes = 0;
  const std::size_t peak = StackProbe::Peak([&]() {
    auto scene = ParseScene(deep, "deep.csg");
    if (!scene.ok()) return;
    auto model = csg::Evaluate(scene->root);
    if (model.ok()) cubes = model->mesh.TriangleCount() / 12;
  });
  EXPECT_EQ(cubes, 1u);
  EXPECT_GT(peak, 0u);
  EXPECT_LT(peak, 1u << 20) << peak << " bytes of the caller's stack";
}

}  // namespace
}  // namespace coons::io
