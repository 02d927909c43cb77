#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "coons/io/atomic_file.h"
#include "coons/io/mesh_readers.h"
#include "coons/io/mesh_writers.h"
#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"
#include "coons/tessellate/primitives.h"

namespace coons::io {
namespace {

namespace fs = std::filesystem;

std::string TempPath(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("coons_io_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return (dir / name).string();
}

kernel::Mesh Sphere() { return *tessellate::SphereMesh(tessellate::SphereSpec{1.5, {12, 12, 2}}); }

TEST(MeshIo, ObjRoundTripIsExact) {
  kernel::Mesh m = Sphere();
  std::string path = TempPath("sphere.obj");
  ASSERT_TRUE(WriteObj(path, m).ok());
  auto back = ReadMesh(path);
  ASSERT_TRUE(back.ok()) << back.error().ToString();
  EXPECT_EQ(back->positions, m.positions);  // 17 significant digits round-trip exactly
  EXPECT_EQ(back->triangles, m.triangles);
}

TEST(MeshIo, ObjWithMaterialsWritesMtl) {
  kernel::Mesh m = Sphere();
  m.SetSourceId(1);
  std::string path = TempPath("coloured.obj");
  ObjOptions opts;
  opts.sourceColors = {std::nullopt, kernel::Vec4(1, 0, 0, 1)};
  ASSERT_TRUE(WriteObj(path, m, opts).ok());
  auto mtl = ReadFile(TempPath("coloured.mtl"));
  ASSERT_TRUE(mtl.ok());
  EXPECT_NE(mtl->find("newmtl source_1\nKd 1 0 0"), std::string::npos);
  auto obj = ReadFile(path);
  EXPECT_NE(obj->find("mtllib coloured.mtl\n"), std::string::npos);
  EXPECT_NE(obj->find("usemtl source_1\n"), std::string::npos);
}

TEST(MeshIo, BinaryStlRoundTripIsClosedWithSameVolume) {
  kernel::Mesh m = Sphere();
  std::string path = TempPath("sphere.stl");
  ASSERT_TRUE(WriteStl(path, m).ok());
  EXPECT_EQ(fs::file_size(path), 84u + 50u * m.TriangleCount());
  auto back = ReadMesh(path);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->VertexCount(), m.VertexCount());  // coincident corners merged
  EXPECT_TRUE(kernel::CheckMesh(*back).Valid());
  EXPECT_NEAR(kernel::SignedVolume(*back), kernel::SignedVolume(m), 1e-6);
}

TEST(MeshIo, DispatchByExtension) {
  EXPECT_EQ(ReadMesh("/nonexistent/x.obj").error().code(), ErrorCode::kIo);
  EXPECT_EQ(ReadMesh("x.fbx").error().ToString(),
            "cannot read 'x.fbx': unknown extension '.fbx' (supported: .obj, .stl, .ply, .off, "
            ".gltf, .glb, .3mf)");
  EXPECT_EQ(WriteMesh(TempPath("x.fbx"), Sphere()).error().code(), ErrorCode::kInvalidArgument);
  EXPECT_TRUE(IsReadableMesh("a/B.PLY"));
  EXPECT_TRUE(IsWritableMesh("b.Off"));
  EXPECT_FALSE(IsWritableMesh("c.scad"));
  // Every format reads back what WriteMesh wrote, by extension alone.
  for (const char* ext : {".obj", ".stl", ".ply", ".off"}) {
    const std::string path = TempPath(std::string("sphere") + ext);
    ASSERT_TRUE(WriteMesh(path, Sphere()).ok()) << ext;
    auto back = ReadMesh(path);
    ASSERT_TRUE(back.ok()) << back.error().ToString();
    EXPECT_EQ(back->TriangleCount(), Sphere().TriangleCount()) << ext;
    EXPECT_NEAR(kernel::SignedVolume(*back), kernel::SignedVolume(Sphere()), 1e-6) << ext;
  }
}

TEST(AtomicFile, FailedWriteLeavesNoFileBehind) {
  std::string path = TempPath("atomic.txt");
  ASSERT_TRUE(WriteFileAtomically(path, [](std::ostream& os) -> Status {
                os << "first";
                return {};
              }).ok());
  Status s = WriteFileAtomically(path, [](std::ostream& os) -> Status {
    os << "partial";
    return MakeError(ErrorCode::kInternal, "writer failed");
  });
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(*ReadFile(path), "first");  // the old file is untouched
  for (const auto& e : fs::directory_iterator(fs::path(path).parent_path()))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
  EXPECT_EQ(WriteStl("/nonexistent/dir/x.stl", Sphere()).error().code(), ErrorCode::kIo);
  kernel::Mesh bad = Sphere();
  bad.triangles.push_back({0, 1, 100000});
  std::string badPath = TempPath("bad.stl");
  EXPECT_FALSE(WriteStl(badPath, bad).ok());
  EXPECT_FALSE(fs::exists(badPath));
}

}  // namespace
}  // namespace coons::io
