// Binary STL corner merging against an independent dedupe: a std::map over the exact float
// coordinates (with -0 taken as +0), vertices numbered in order of first occurrence.
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "coons/io/mesh_readers.h"

namespace coons::io {
namespace {

using Corner = std::array<float, 3>;

std::string BinaryStl(const std::vector<Corner>& corners) {
  std::string b(84, '\0');
  const auto n = static_cast<std::uint32_t>(corners.size() / 3);
  std::memcpy(&b[80], &n, 4);
  for (std::size_t t = 0; t < n; ++t) {
    b.append(12, '\0');  // normal
    for (int k = 0; k < 3; ++k)
      b.append(reinterpret_cast<const char*>(corners[3 * t + k].data()), 12);
    b.append(2, '\0');
  }
  return b;
}

void ExpectMatchesMapDedupe(const std::vector<Corner>& corners) {
  std::map<Corner, std::uint32_t> ids;
  std::vector<Corner> vertices;
  std::vector<std::uint32_t> index;
  for (const Corner& c : corners) {
    const Corner key = {c[0] == 0 ? 0.0f : c[0], c[1] == 0 ? 0.0f : c[1], c[2] == 0 ? 0.0f : c[2]};
    auto [it, inserted] = ids.emplace(key, static_cast<std::uint32_t>(vertices.size()));
    if (inserted) vertices.push_back(key);
    index.push_back(it->second);
  }
  auto file = ParseStl(BinaryStl(corners), "weld.stl");
  ASSERT_TRUE(file.ok()) << file.error().ToString();
  const kernel::Mesh& m = file->mesh;
  ASSERT_EQ(m.VertexCount(), vertices.size());
  ASSERT_EQ(m.TriangleCount(), corners.size() / 3);
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    ASSERT_EQ(m.positions[v].x, vertices[v][0]) << "vertex " << v;
    ASSERT_EQ(m.positions[v].y, vertices[v][1]) << "vertex " << v;
    ASSERT_EQ(m.positions[v].z, vertices[v][2]) << "vertex " << v;
    ASSERT_FALSE(std::signbit(m.positions[v].x) && m.positions[v].x == 0) << "vertex " << v;
  }
  for (std::size_t i = 0; i < index.size(); ++i)
    ASSERT_EQ(m.triangles[i / 3][i % 3], index[i]) << "corner " << i;
}

// A pool of points whose coordinates come from a few values (many points share one or two
// coordinates, some differ by one ulp, zeros of both signs), used by triangles both near each
// other in the file (as exporters write them) and scattered (so that the recent-corner table
// misses and the full table is searched).
TEST(StlWeld, SharedCornersMatchAMapDedupe) {
  std::mt19937 rng(14);
  std::vector<float> values = {0.0f, -0.0f, 1.0f, std::nextafter(1.0f, 2.0f), -1.0f, 1e-30f};
  std::uniform_real_distribution<float> real(-100.0f, 100.0f);
  while (values.size() < 60) values.push_back(real(rng));
  std::uniform_int_distribution<std::size_t> pick(0, values.size() - 1);
  std::vector<Corner> pool(60000);
  for (Corner& p : pool) p = {values[pick(rng)], values[pick(rng)], values[pick(rng)]};
  std::vector<Corner> corners;
  std::uniform_int_distribution<std::size_t> anywhere(0, pool.size() - 1);
  std::uniform_int_distribution<int> near(-40, 40);
  std::size_t at = 0;
  for (int t = 0; t < 200000; ++t) {
    at = (at + 1) % pool.size();
    for (int k = 0; k < 3; ++k) {
      const std::size_t i =
          t % 7 == 0 ? anywhere(rng) : (at + pool.size() + near(rng)) % pool.size();
      corners.push_back(pool[i]);
    }
  }
  ExpectMatchesMapDedupe(corners);
}

// Nearly every corner distinct: the full table grows several times while being filled.
TEST(StlWeld, DistinctCornersMatchAMapDedupe) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> real(-1.0f, 1.0f);
  std::vector<Corner> corners(3 * 60000);
  for (Corner& c : corners) c = {real(rng), real(rng), real(rng)};
  for (std::size_t i = 5; i < corners.size(); i += 11) corners[i] = corners[i / 2];
  ExpectMatchesMapDedupe(corners);
}

// Non-finite coordinates are found while merging; the error names the first one.
TEST(StlWeld, NonFiniteCornerLaterInTheFileIsLocated) {
  std::vector<Corner> corners(3 * 1000, Corner{1, 2, 3});
  corners[3 * 700 + 2][1] = std::numeric_limits<float>::quiet_NaN();
  corners[3 * 800][0] = std::numeric_limits<float>::infinity();
  auto file = ParseStl(BinaryStl(corners), "n.stl");
  ASSERT_FALSE(file.ok());
  // Triangle 700 starts at 84 + 50 * 700; its third corner's y is 12 + 24 + 4 bytes in.
  EXPECT_EQ(file.error().ToString(), "n.stl: at byte " + std::to_string(84 + 50 * 700 + 40) +
                                         ": binary STL triangle 700 has a non-finite coordinate");
}

TEST(StlWeld, EmptyFileHasNoVertices) { ExpectMatchesMapDedupe({}); }

}  // namespace
}  // namespace coons::io
