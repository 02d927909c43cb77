#include "coons/render/rasterizer.h"

#include <gtest/gtest.h>

#include <vector>

namespace coons::render {
namespace {

using kernel::Vec2;

// A fan of triangles around a centre (both windings, vertices at awkward sub-pixel
// positions): every sample inside the fan's polygon is covered exactly once.
TEST(Rasterizer, TopLeftRuleFanHasNoDoubleCoverageAndNoHoles) {
  const int W = 64, H = 64;
  for (int variant = 0; variant < 4; ++variant) {
    std::vector<int> count(W * H, 0);
    const Vec2 c(31.5 + 0.37 * variant, 30.25 + 0.11 * variant);
    const int n = 13 + variant;
    std::vector<Vec2> ring;
    for (int i = 0; i < n; ++i) {
      const double a = 2 * kernel::kPi * i / n + 0.1 * variant;
      ring.push_back(c + (20.0 + 3.0 * (i % 3)) * Vec2(std::cos(a), std::sin(a)));
    }
    // Add axis-aligned and exactly-on-sample edges too: snap some ring points to centres.
    ring[0] = Vec2(std::floor(ring[0].x) + 0.5, std::floor(ring[0].y) + 0.5);
    ring[3].y = ring[2].y;  // A horizontal edge.
    for (int i = 0; i < n; ++i) {
      std::array<Vec2, 3> t = {c, ring[i], ring[(i + 1) % n]};
      if (i % 2) std::swap(t[1], t[2]);  // Mixed windings must not matter.
      ForEachCoveredSample(t, W, H, [&](int x, int y) { ++count[y * W + x]; });
    }
    // Inside test for the star-shaped polygon: point p is inside if it is in some fan
    // triangle (closed); samples strictly inside must have count 1, none may exceed 1.
    auto side = [](Vec2 a, Vec2 b, Vec2 p) {
      return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
    };
    int inside = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        ASSERT_LE(count[y * W + x], 1) << "sample " << x << "," << y << " drawn twice";
        const Vec2 p(x + 0.5, y + 0.5);
        for (int i = 0; i < n; ++i) {
          const Vec2 a = ring[i], b = ring[(i + 1) % n];
          const double s0 = side(c, a, p), s1 = side(a, b, p), s2 = side(b, c, p);
          const double eps = 1e-3;
          if ((s0 > eps && s1 > eps && s2 > eps) || (s0 < -eps && s1 < -eps && s2 < -eps)) {
            ASSERT_EQ(count[y * W + x], 1) << "hole at " << x << "," << y;
            ++inside;
          }
        }
      }
    EXPECT_GT(inside, 1000);
  }
}

TEST(Rasterizer, GridOfTrianglesCoversEverySampleOnce) {
  const int W = 40, H = 30;
  std::vector<int> count(W * H, 0);
  // A 5 x 5 grid of quads with jittered interior points, covering [0, 40] x [0, 30].
  auto P = [](int i, int j) {
    double x = 8.0 * i, y = 6.0 * j;
    if (i > 0 && i < 5) x += 0.5 * std::sin(3.0 * i + j);
    if (j > 0 && j < 5) y += 0.5 * std::cos(i + 2.0 * j);
    return Vec2(x, y);
  };
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      ForEachCoveredSample({P(i, j), P(i + 1, j), P(i + 1, j + 1)}, W, H,
                           [&](int x, int y) { ++count[y * W + x]; });
      ForEachCoveredSample({P(i, j), P(i + 1, j + 1), P(i, j + 1)}, W, H,
                           [&](int x, int y) { ++count[y * W + x]; });
    }
  for (int k = 0; k < W * H; ++k) ASSERT_EQ(count[k], 1) << "sample " << k % W << "," << k / W;
}

TEST(Rasterizer, SampleExactlyOnSharedEdgeGoesToOneTriangle) {
  // The diagonal passes exactly through sample centres (x + 0.5, y + 0.5) with x == y.
  int a = 0, b = 0;
  ForEachCoveredSample({Vec2(0, 0), Vec2(8, 0), Vec2(8, 8)}, 8, 8,
                       [&](int x, int y) { a += x == y; });
  ForEachCoveredSample({Vec2(0, 0), Vec2(8, 8), Vec2(0, 8)}, 8, 8,
                       [&](int x, int y) { b += x == y; });
  EXPECT_EQ(a + b, 8);
  EXPECT_TRUE(a == 0 || b == 0);
}

TEST(Rasterizer, TopLeftClassification) {
  // With y down and the inside to the right of a->b... a top edge runs left to right.
  EXPECT_TRUE(IsTopLeft(0, 0, 10, 0));
  EXPECT_FALSE(IsTopLeft(10, 0, 0, 0));
  EXPECT_TRUE(IsTopLeft(0, 10, 0, 0));   // Going up: left edge.
  EXPECT_FALSE(IsTopLeft(0, 0, 0, 10));  // Going down: right edge.
}

TEST(Rasterizer, DegenerateTriangleCoversNothing) {
  int n = 0;
  ForEachCoveredSample({Vec2(0, 0), Vec2(5, 5), Vec2(10, 10)}, 16, 16, [&](int, int) { ++n; });
  EXPECT_EQ(n, 0);
}

}  // namespace
}  // namespace coons::render
