// 3MF export and import, checked with lib3mf's own reader: the colours must be referenced
// from the triangles (so that a slicer shows them), not only declared.
#include "coons/io/threemf.h"

#include <Model/COM/NMR_DLLInterfaces.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <random>

#include "coons/io/atomic_file.h"
#include "coons/io/mesh_readers.h"
#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"
#include "coons/tessellate/primitives.h"

namespace coons::io {
namespace {

namespace fs = std::filesystem;

std::string TempPath(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("coons_3mf_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return (dir / name).string();
}

kernel::Mesh Cube(double x0 = 0.0) {
  kernel::Mesh m = *tessellate::CubeMesh(tessellate::CubeSpec{{2.0, 2.0, 2.0}, false});
  for (auto& p : m.positions) p.x += x0;
  return m;
}

// Two cubes from two sources, as two objects.
kernel::Mesh TwoCubes() {
  kernel::Mesh a = Cube();
  a.SetSourceId(0);
  kernel::Mesh b = Cube(5.0);
  b.SetSourceId(1);
  a.Append(b);
  return a;
}

ThreeMfOptions TwoColours() {
  ThreeMfOptions o;
  o.scene.sourceColors = {kernel::Vec4(1.0, 0.0, 0.0, 1.0), kernel::Vec4(0.0, 0.0, 1.0, 0.5)};
  o.scene.sourceObjects = {0, 1};
  o.scene.objectNames = {"left", "right"};
  return o;
}

// What lib3mf's reader (independent of Coons' reader) finds in a package.
struct Lib3mfView {
  DWORD unit = 99;
  std::vector<std::string> names;
  std::vector<DWORD> triangles;                    // per mesh object
  std::map<std::string, DWORD> trianglesByColour;  // "#RRGGBBAA" of each triangle's material
};

std::string Hex(BYTE r, BYTE g, BYTE b, BYTE a) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02X%02X%02X%02X", r, g, b, a);
  return buf;
}

Lib3mfView ReadWithLib3mf(const std::string& path) {
  Lib3mfView view;
  NMR::PLib3MFModel* model = nullptr;
  EXPECT_EQ(NMR::lib3mf_createmodel(&model), 0);
  NMR::PLib3MFModelReader* reader = nullptr;
  EXPECT_EQ(NMR::lib3mf_model_queryreader(model, "3mf", &reader), 0);
  std::string bytes = *ReadFile(path);
  EXPECT_EQ(NMR::lib3mf_reader_readfrombuffer(reader, reinterpret_cast<BYTE*>(bytes.data()),
                                              bytes.size()),
            0);
  NMR::lib3mf_model_getunit(model, &view.unit);
  NMR::PLib3MFModelResourceIterator* it = nullptr;
  EXPECT_EQ(NMR::lib3mf_model_getmeshobjects(model, &it), 0);
  BOOL more = false;
  while (NMR::lib3mf_resourceiterator_movenext(it, &more) == 0 && more) {
    NMR::PLib3MFModelResource* obj = nullptr;
    NMR::lib3mf_resourceiterator_getcurrent(it, &obj);
    char name[256] = {};
    ULONG needed = 0;
    NMR::lib3mf_object_getnameutf8(obj, name, sizeof name, &needed);
    view.names.push_back(name);
    DWORD count = 0;
    NMR::lib3mf_meshobject_gettrianglecount(obj, &count);
    view.triangles.push_back(count);
    NMR::PLib3MFPropertyHandler* props = nullptr;
    NMR::lib3mf_meshobject_createpropertyhandler(obj, &props);
    std::vector<DWORD> groups(count), indices(count);
    EXPECT_EQ(
        NMR::lib3mf_propertyhandler_getbasematerialarray(props, groups.data(), indices.data()), 0);
    for (DWORD t = 0; t < count; ++t) {
      if (groups[t] == 0) {
        ++view.trianglesByColour["none"];
        continue;
      }
      NMR::PLib3MFModelBaseMaterial* group = nullptr;
      NMR::lib3mf_model_getbasematerialbyid(model, groups[t], &group);
      BYTE r = 0, g = 0, b = 0, a = 0;
      NMR::lib3mf_basematerial_getdisplaycolor(group, indices[t], &r, &g, &b, &a);
      ++view.trianglesByColour[Hex(r, g, b, a)];
      NMR::lib3mf_release(group);
    }
    NMR::lib3mf_release(props);
    NMR::lib3mf_release(obj);
  }
  NMR::lib3mf_release(it);
  NMR::lib3mf_release(reader);
  NMR::lib3mf_release(model);
  return view;
}

TEST(ThreeMf, Lib3mfSeesObjectsAndColoursOnTheTriangles) {
  const std::string path = TempPath("two.3mf");
  ASSERT_TRUE(WriteThreeMf(path, TwoCubes(), TwoColours()).ok());
  const Lib3mfView view = ReadWithLib3mf(path);
  EXPECT_EQ(view.unit, static_cast<DWORD>(NMR::MODELUNIT_MILLIMETER));
  EXPECT_EQ(view.names, (std::vector<std::string>{"left", "right"}));
  EXPECT_EQ(view.triangles, (std::vector<DWORD>{12, 12}));
  // Red, and blue at alpha 0.5 -> round(127.5) = 128 = 0x80.
  EXPECT_EQ(view.trianglesByColour,
            (std::map<std::string, DWORD>{{"#FF0000FF", 12}, {"#0000FF80", 12}}));
}

TEST(ThreeMf, FlattenedIsOneObject) {
  ThreeMfOptions o = TwoColours();
  o.scene.flatten = true;
  ASSERT_TRUE(WriteThreeMf(TempPath("flat.3mf"), TwoCubes(), o).ok());
  const Lib3mfView view = ReadWithLib3mf(TempPath("flat.3mf"));
  EXPECT_EQ(view.triangles, (std::vector<DWORD>{24}));
  EXPECT_EQ(view.trianglesByColour.size(), 2u);
}

TEST(ThreeMf, UnitsAreDeclared) {
  ThreeMfOptions o;
  o.units = "inch";
  ASSERT_TRUE(WriteThreeMf(TempPath("inch.3mf"), Cube(), o).ok());
  EXPECT_EQ(ReadWithLib3mf(TempPath("inch.3mf")).unit, static_cast<DWORD>(NMR::MODELUNIT_INCH));
  o.units = "cm";
  ASSERT_TRUE(WriteThreeMf(TempPath("cm.3mf"), Cube(), o).ok());
  EXPECT_EQ(ReadWithLib3mf(TempPath("cm.3mf")).unit, static_cast<DWORD>(NMR::MODELUNIT_CENTIMETER));
  o.units = "furlong";
  EXPECT_EQ(WriteThreeMf(TempPath("f.3mf"), Cube(), o).error().code(), ErrorCode::kInvalidArgument);
  EXPECT_FALSE(fs::exists(TempPath("f.3mf")));
}

TEST(ThreeMf, UncolouredMeshesCarryNoMaterials) {
  ASSERT_TRUE(WriteThreeMf(TempPath("plain.3mf"), Cube()).ok());
  const Lib3mfView view = ReadWithLib3mf(TempPath("plain.3mf"));
  EXPECT_EQ(view.trianglesByColour, (std::map<std::string, DWORD>{{"none", 12}}));
}

TEST(ThreeMf, RoundTripKeepsTrianglesVolumeAndColours) {
  kernel::Mesh m = TwoCubes();
  ASSERT_TRUE(WriteThreeMf(TempPath("round.3mf"), m, TwoColours()).ok());
  auto back = ReadThreeMf(TempPath("round.3mf"));
  ASSERT_TRUE(back.ok()) << back.error().ToString();
  EXPECT_EQ(back->mesh.TriangleCount(), m.TriangleCount());
  EXPECT_EQ(back->mesh.VertexCount(), m.VertexCount());
  EXPECT_TRUE(kernel::CheckMesh(back->mesh).Valid());
  EXPECT_DOUBLE_EQ(kernel::SignedVolume(back->mesh), 16.0);  // small integers print exactly
  ASSERT_EQ(back->sourceColors.size(), 2u);
  ASSERT_TRUE(back->sourceColors[0] && back->sourceColors[1]);
  EXPECT_EQ(*back->sourceColors[0], kernel::Vec4(1, 0, 0, 1));
  EXPECT_EQ(*back->sourceColors[1], kernel::Vec4(0, 0, 1, 128 / 255.0));
  // Through the dispatch too.
  auto mesh = ReadMesh(TempPath("round.3mf"));
  ASSERT_TRUE(mesh.ok());
  EXPECT_EQ(mesh->TriangleCount(), 24u);
}

// lib3mf 1.8 prints coordinates with six decimals, truncated.
TEST(ThreeMf, RoundTripOfASphereIsWithinTheSixDecimalsLib3mfPrints) {
  kernel::Mesh m = *tessellate::SphereMesh(tessellate::SphereSpec{1.5, {24, 24, 2}});
  ASSERT_TRUE(WriteThreeMf(TempPath("sphere.3mf"), m).ok());
  auto back = ReadThreeMf(TempPath("sphere.3mf"));
  ASSERT_TRUE(back.ok());
  ASSERT_EQ(back->mesh.TriangleCount(), m.TriangleCount());
  for (std::size_t t = 0; t < m.TriangleCount(); ++t)
    for (int k = 0; k < 3; ++k) {
      const kernel::Vec3 d =
          back->mesh.positions[back->mesh.triangles[t][k]] - m.positions[m.triangles[t][k]];
      // Six decimals, after rounding to float32 and before reading as float32 again.
      ASSERT_LE(std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)}), 1.0e-6 + 2.4e-7) << t;
    }
  // lib3mf truncates, so every point moves toward zero: the volume changes by at most the
  // area (below the ball's 4 pi r^2) times the largest move.
  EXPECT_NEAR(kernel::SignedVolume(back->mesh), kernel::SignedVolume(m),
              4.0 * kernel::kPi * 1.5 * 1.5 * 1.24e-6);
}

TEST(ThreeMf, MalformedPackagesAreRejected) {
  ASSERT_TRUE(WriteThreeMf(TempPath("good.3mf"), Cube()).ok());
  const std::string good = *ReadFile(TempPath("good.3mf"));
  for (const std::string& bad : {std::string("not a zip"), good.substr(0, good.size() / 2),
                                 good.substr(0, 30), std::string()}) {
    auto r = ParseThreeMf(bad, "bad.3mf");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code(), ErrorCode::kParse) << r.error().ToString();
    EXPECT_EQ(r.error().message().rfind("bad.3mf: ", 0), 0u) << r.error().ToString();
  }
  MeshReadOptions limit;
  limit.maxTriangles = 11;
  EXPECT_EQ(ReadThreeMf(TempPath("good.3mf"), limit).error().code(), ErrorCode::kLimitExceeded);
}

TEST(ThreeMf, FailedWriteLeavesTheOldFile) {
  const std::string path = TempPath("keep.3mf");
  ASSERT_TRUE(WriteThreeMf(path, Cube()).ok());
  const std::string old = *ReadFile(path);
  kernel::Mesh broken = Cube();
  broken.triangles[0][0] = 99;
  EXPECT_EQ(WriteThreeMf(path, broken).error().code(), ErrorCode::kInvalidArgument);
  EXPECT_EQ(*ReadFile(path), old);
}

}  // namespace
}  // namespace coons::io

namespace coons::io {
namespace {

// Bounded mutation fuzzing of a 3MF package through lib3mf: errors, never a crash.
TEST(ThreeMfFuzz, MutatedPackagesNeverCrash) {
  ThreeMfOptions options;
  options.scene.sourceColors = {kernel::Vec4(1, 0, 0, 1)};
  kernel::Mesh m = Cube();
  m.SetSourceId(0);
  ASSERT_TRUE(WriteThreeMf(TempPath("seed.3mf"), m, options).ok());
  const std::string seed = *ReadFile(TempPath("seed.3mf"));
  std::mt19937 rng(20261222);
  for (int i = 0; i < 300; ++i) {
    std::string s = seed;
    for (int e = 0; e < 1 + static_cast<int>(rng() % 3); ++e) {
      const std::size_t at = rng() % s.size();
      s[at] = static_cast<char>(rng());
    }
    auto r = ParseThreeMf(s, "fuzz.3mf");
    if (r.ok()) {
      EXPECT_TRUE(r->mesh.IndicesValid());
    } else {
      EXPECT_TRUE(r.error().code() == ErrorCode::kParse ||
                  r.error().code() == ErrorCode::kLimitExceeded)
          << r.error().ToString();
    }
  }
}

}  // namespace
}  // namespace coons::io
