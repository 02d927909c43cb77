#pragma once
// A seeded, bounded mutation fuzzer over the mesh readers (ParseObj, ParseStl, ParsePly,
// ParseOff), with test::Mutator's mutations (tests/apps/input_fuzz.h). Shared by the short run
// in ctest (mesh_fuzz_format_test.cpp) and the long one in bench/io (bench_mesh_fuzz).
//
// What must hold for every input: the reader returns (no crash, no hang: inputs stay under
// 1 MiB and maxTriangles bounds the work); an error has a location (file:line or a byte
// offset); a mesh has valid indices, finite coordinates, and one source id per triangle
// indexing its materials when it has any.

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "apps/input_fuzz.h"
#include "coons/io/mesh_readers.h"

namespace coons::test {

/// Small files in every format and variant the readers take.
inline std::vector<FuzzInput> MeshFuzzSeeds() {
  std::vector<FuzzInput> seeds;
  seeds.push_back({"quads.obj",
                   "# cube\nmtllib none.mtl\no cube\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                   "v 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\nvt 0 0\nvn 0 0 1\nusemtl red\n"
                   "f 1/1/1 4/1/1 3/1/1 2/1/1\nf 5//1 6//1 7//1 8//1\ng side\nusemtl blue\n"
                   "f -8 -7 -3 -4\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n"});
  seeds.push_back({"ngon.obj", "v 0 0 0\nv 2 0 0\nv 2 2 0\nv 1 0.5 0\nv 0 2 0\nf 1 2 3 4 5\n"});
  seeds.push_back({"tetra.stl",
                   "solid t\nfacet normal 0 0 -1\nouter loop\nvertex 0 0 0\nvertex 0 1 0\n"
                   "vertex 1 0 0\nendloop\nendfacet\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\n"
                   "vertex 1 0 0\nvertex 0 0 1\nendloop\nendfacet\nendsolid t\n"});
  {
    std::string b(84, '\0');
    const std::uint32_t n = 2;
    std::memcpy(&b[80], &n, 4);
    const float tris[2][12] = {{0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0},
                               {0, 0, 1, 0, 0, 0, 0, 0, 1, 1, 0, 0}};
    for (const auto& t : tris) {
      b.append(reinterpret_cast<const char*>(t), 48);
      b.append(2, '\0');
    }
    seeds.push_back({"tetra_binary.stl", b});
  }
  seeds.push_back(
      {"square.ply",
       "ply\nformat ascii 1.0\ncomment c\nelement vertex 4\nproperty float x\n"
       "property float y\nproperty float z\nproperty uchar red\nproperty uchar green\n"
       "property uchar blue\nelement face 1\nproperty list uchar int vertex_indices\n"
       "end_header\n0 0 0 255 0 0\n1 0 0 0 255 0\n1 1 0 0 0 255\n0 1 0 9 9 9\n4 0 1 2 3\n"});
  for (const bool big : {false, true}) {
    std::string b = std::string("ply\nformat ") +
                    (big ? "binary_big_endian" : "binary_little_endian") +
                    " 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
                    "property double z\nproperty short extra\nelement face 1\n"
                    "property list uchar uint vertex_indices\nelement edge 1\n"
                    "property int a\nproperty int b\nend_header\n";
    auto put = [&](const void* p, int n) {
      std::string s(static_cast<const char*>(p), n);
      if (big) std::reverse(s.begin(), s.end());
      b += s;
    };
    const double xyz[3][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    for (const auto& v : xyz) {
      for (double c : v) put(&c, 8);
      const std::int16_t extra = 7;
      put(&extra, 2);
    }
    const std::uint8_t three = 3;
    put(&three, 1);
    for (std::uint32_t i = 0; i < 3; ++i) put(&i, 4);
    for (std::int32_t i = 0; i < 2; ++i) put(&i, 4);
    seeds.push_back({big ? "tri_be.ply" : "tri_le.ply", b});
  }
  seeds.push_back({"cube.off",
                   "OFF\n# cube\n8 6 12\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                   "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4 1 0 0\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n"});
  return seeds;
}

struct MeshFuzzReport {
  int inputs = 0;
  int errors = 0;  ///< inputs refused with an error (as malformed input should be)
  std::vector<std::string> failures;
  double slowestSeconds = 0;  ///< the slowest single parse
  std::string slowest;        ///< which seed and input that was
};

/// Parses `bytes` with the reader for `name`'s extension.
inline Result<io::MeshFile> ParseMeshBytes(const std::string& name, const std::string& bytes,
                                           const io::MeshReadOptions& options) {
  const std::string ext = io::LowerExtension(name);
  if (ext == ".obj") return io::ParseObj(bytes, name, options);
  if (ext == ".stl") return io::ParseStl(bytes, name, options);
  if (ext == ".ply") return io::ParsePly(bytes, name, options);
  return io::ParseOff(bytes, name, options);
}

/// What is wrong with a reader's answer, or "" when it is acceptable.
inline std::string CheckMeshAnswer(const Result<io::MeshFile>& r) {
  if (!r.ok()) {
    const auto& loc = r.error().loc();
    const bool located = loc && (loc->line > 0 || r.error().message().rfind("at byte ", 0) == 0);
    if (!located && r.error().code() == ErrorCode::kParse)
      return "unlocated error: " + r.error().ToString();
    return "";
  }
  const kernel::Mesh& m = r->mesh;
  if (!m.IndicesValid()) return "invalid indices";
  for (const kernel::Vec3& p : m.positions)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      return "non-finite vertex";
  for (std::uint32_t id : m.sourceIds)
    if (id >= r->materials.size()) return "source id without a material";
  if (!r->vertexColors.empty() && r->vertexColors.size() != m.positions.size())
    return "vertex colours do not match the vertices";
  return "";
}

inline MeshFuzzReport RunMeshFuzz(std::uint64_t seed, int inputs,
                                  std::uint64_t maxTriangles = 100000) {
  MeshFuzzReport report;
  const std::vector<FuzzInput> seeds = MeshFuzzSeeds();
  Mutator mutator(seed, seeds);
  io::MeshReadOptions options;
  options.maxTriangles = maxTriangles;
  for (int i = 0; i < inputs; ++i) {
    const FuzzInput& s = seeds[static_cast<std::size_t>(i) % seeds.size()];
    const std::string bytes = mutator.Mutate(s.bytes);
    // Named without a folder: a mutated mtllib resolves against the working folder, where
    // no such library exists.
    const auto t0 = std::chrono::steady_clock::now();
    auto r = ParseMeshBytes(s.name, bytes, options);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (seconds > report.slowestSeconds) {
      report.slowestSeconds = seconds;
      report.slowest =
          s.name + " input " + std::to_string(i) + " (" + std::to_string(bytes.size()) + " bytes)";
    }
    ++report.inputs;
    if (!r.ok()) ++report.errors;
    const std::string problem = CheckMeshAnswer(r);
    if (!problem.empty())
      report.failures.push_back(s.name + " input " + std::to_string(i) + ": " + problem);
  }
  return report;
}

}  // namespace coons::test
