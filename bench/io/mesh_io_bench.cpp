// Mesh file reading and writing speed: Coons' readers beside tinyobjloader (OBJ) and assimp
// (OBJ, STL, PLY) on the same generated files, in the same process. Every reader's result is
// checked against Coons' (triangle count and the sum of all corner coordinates) before its
// time counts. Prints a Markdown table.
//
//   bench_mesh_io [--triangles 1000000,10000000] [--dir /tmp/coons_mesh_bench] [--repeat 3]
//
//   --only <part of a label>, e.g. --only .obj or --only ascii
// Files are generated (a closed, wavy torus grid) and deleted afterwards.
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <sys/resource.h>
#include <tbb/global_control.h>
#include <tiny_obj_loader.h>

#include <assimp/Importer.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "coons/io/mesh_readers.h"
#include "coons/io/mesh_writers.h"

namespace {

using coons::kernel::Mesh;
namespace fs = std::filesystem;

// A torus grid of about `triangles` triangles with irrational-looking coordinates (full
// double digits in text formats).
Mesh Torus(std::size_t triangles) {
  const std::size_t n = static_cast<std::size_t>(std::sqrt(triangles / 2.0));
  const std::size_t m = triangles / (2 * n);
  Mesh mesh;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < m; ++j) {
      const double u = 2 * M_PI * i / n, v = 2 * M_PI * j / m;
      const double r = 1 + 0.3 * std::cos(v) + 0.01 * std::sin(7 * u);
      mesh.positions.push_back({r * std::cos(u), r * std::sin(u), 0.3 * std::sin(v)});
    }
  auto id = [&](std::size_t i, std::size_t j) {
    return static_cast<std::uint32_t>((i % n) * m + j % m);
  };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < m; ++j) {
      mesh.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      mesh.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return mesh;
}

struct Summary {
  std::size_t triangles = 0;
  double sum = 0;  // of all corner coordinates
};

Summary Summarize(const Mesh& m) {
  Summary s{m.triangles.size(), 0};
  for (const auto& t : m.triangles)
    for (auto v : t)
      s.sum += std::abs(m.positions[v].x) + std::abs(m.positions[v].y) + std::abs(m.positions[v].z);
  return s;
}

struct Time {
  double wall = 1e30, cpu = 1e30;  // best of the repeats, seconds
};

double CpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// The machine may be shared: CPU time (user + system, page faults included) is the steadier
// measure; wall time is what a user waits.
Time Measure(const std::function<void()>& f, int repeat) {
  Time best;
  for (int r = 0; r < repeat; ++r) {
    const double c0 = CpuSeconds();
    const auto t0 = std::chrono::steady_clock::now();
    f();
    best.wall = std::min(
        best.wall, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    best.cpu = std::min(best.cpu, CpuSeconds() - c0);
  }
  return best;
}

Summary ReadWithAssimp(const std::string& path) {
  Assimp::Importer imp;
  const aiScene* scene = imp.ReadFile(path, 0);
  Summary s;
  if (!scene) {
    std::cerr << "assimp failed on " << path << ": " << imp.GetErrorString() << "\n";
    return s;
  }
  for (unsigned k = 0; k < scene->mNumMeshes; ++k) {
    const aiMesh* m = scene->mMeshes[k];
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      const aiFace& face = m->mFaces[f];
      if (face.mNumIndices != 3) continue;
      ++s.triangles;
      for (unsigned c = 0; c < 3; ++c) {
        const aiVector3D& p = m->mVertices[face.mIndices[c]];
        s.sum += std::abs(double(p.x)) + std::abs(p.y) + std::abs(p.z);
      }
    }
  }
  return s;
}

Summary TinyObj(const std::string& path) {
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  Summary s;
  if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, path.c_str(), nullptr, true)) {
    std::cerr << "tinyobjloader failed: " << err << "\n";
    return s;
  }
  for (const auto& sh : shapes) {
    s.triangles += sh.mesh.num_face_vertices.size();
    for (const auto& i : sh.mesh.indices)
      for (int k = 0; k < 3; ++k) s.sum += std::abs(attrib.vertices[3 * i.vertex_index + k]);
  }
  return s;
}

bool Same(const Summary& a, const Summary& b, double relTol) {
  return a.triangles == b.triangles && std::abs(a.sum - b.sum) <= relTol * (1 + std::abs(a.sum));
}

std::string Fixed(double v, int digits) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::size_t> sizes = {1000000, 10000000};
  std::string dir = (fs::temp_directory_path() / "coons_mesh_bench").string();
  int repeat = 3;
  bool peers = true;  // --peers 0: Coons only (for profiling)
  std::string only;   // a label part, e.g. "obj" or "ascii"
  for (int i = 1; i + 1 < argc; i += 2) {
    std::string a = argv[i];
    if (a == "--triangles") {
      sizes.clear();
      std::stringstream ss(argv[i + 1]);
      for (std::string t; std::getline(ss, t, ',');) sizes.push_back(std::stoull(t));
    } else if (a == "--dir") {
      dir = argv[i + 1];
    } else if (a == "--peers") {
      peers = std::string(argv[i + 1]) != "0";
    } else if (a == "--only") {
      only = argv[i + 1];
    } else if (a == "--repeat") {
      repeat = std::stoi(argv[i + 1]);
    }
  }
  fs::create_directories(dir);
  std::cout << "| file | MB | Coons read, 1 thread: CPU s | tinyobjloader CPU s | assimp CPU s "
               "| fastest peer / Coons (CPU) | Coons read, all threads: wall s | Coons write, 1 "
               "thread: CPU s |\n"
               "|---|---:|---:|---:|---:|---:|---:|---:|\n";
  int failures = 0;
  for (std::size_t n : sizes) {
    const Mesh mesh = Torus(n);
    const Summary expected = Summarize(mesh);
    struct Case {
      std::string ext;
      bool ascii;
      bool tinyobj;
    };
    for (const Case& c :
         {Case{".obj", false, true}, Case{".stl", false, false}, Case{".ply", false, false},
          Case{".stl", true, false}, Case{".ply", true, false}}) {
      const std::string label =
          std::to_string(n / 1000000) + "M" + (c.ascii ? "_ascii" : "") + c.ext;
      if (!only.empty() && label.find(only) == std::string::npos) continue;
      const std::string path = (fs::path(dir) / ("torus_" + label)).string();
      coons::io::MeshWriteOptions w;
      w.ascii = c.ascii;
      Time write;
      {
        tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
        write =
            Measure([&] { (void)coons::io::WriteMesh(path, mesh, w); }, std::max(1, repeat - 1));
      }
      const double mb = fs::file_size(path) / 1e6;
      Summary ours;
      const Time parallel = Measure(
          [&] {
            auto r = coons::io::ReadMesh(path, {0});
            if (r.ok())
              ours = Summarize(*r);
            else
              std::cerr << r.error().ToString() << "\n";
          },
          repeat);
      Time serial;
      {
        tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
        serial = Measure([&] { (void)coons::io::ReadMesh(path, {0}); }, repeat);
      }
      // STL stores floats: compare with the float-rounded sum loosely; text formats exactly.
      const double tol = c.ext == ".stl" ? 1e-6 : 1e-9;
      if (!Same(ours, expected, tol)) {
        std::cerr << label << ": Coons read " << ours.triangles << " triangles, sum " << ours.sum
                  << "; expected " << expected.triangles << ", " << expected.sum << "\n";
        ++failures;
      }
      Time tiny, assimp;
      if (c.tinyobj && peers) {
        Summary s;
        tiny = Measure([&] { s = TinyObj(path); }, repeat);
        if (!Same(s, ours, 1e-9)) {
          std::cerr << label << ": tinyobjloader disagrees (" << s.triangles << ", " << s.sum
                    << ")\n";
          ++failures;
        }
      }
      if (peers) {
        Summary s;
        assimp = Measure([&] { s = ReadWithAssimp(path); }, repeat);
        if (!Same(s, ours, 1e-5)) {  // assimp keeps floats
          std::cerr << label << ": assimp disagrees (" << s.triangles << ", " << s.sum << ")\n";
          ++failures;
        }
      }
      const double peer = std::min(tiny.cpu, assimp.cpu);
      std::cout << "| " << label << " | " << Fixed(mb, 0) << " | " << Fixed(serial.cpu, 3) << " | "
                << (c.tinyobj && peers ? Fixed(tiny.cpu, 3) : "-") << " | "
                << (peers ? Fixed(assimp.cpu, 3) : "-") << " | "
                << (peers ? Fixed(peer / serial.cpu, 1) + "x" : "-") << " | "
                << Fixed(parallel.wall, 3) << " | " << Fixed(write.cpu, 3) << " |\n"
                << std::flush;
      fs::remove(path);
    }
  }
  fs::remove_all(dir);
  return failures == 0 ? 0 : 1;
}
