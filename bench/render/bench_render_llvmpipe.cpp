// Coons' rasterizer against Mesa's llvmpipe (OSMesa), same meshes, view and shading,
// timed in one run. llvmpipe reads LP_NUM_THREADS once per process, so each llvmpipe thread
// count runs in a child process of this program (`--peer-child`), spawned with the variable
// set; Coons runs in the parent with the same thread count.
//
// Usage: bench_render_llvmpipe [--frames N] [--rounds R] [--images DIR] [--quick] [--coons-only]
// [--filter SUBSTRING] Prints Markdown tables (the ones in docs/benchmarks.md).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "bench_meshes.h"
#include "coons/io/png.h"
#include "coons/render/normals.h"
#include "coons/render/renderer.h"
#include "osmesa_peer.h"

namespace {

using namespace coons;
using namespace coons::bench;

constexpr int kWidth = 1920, kHeight = 1080;
const int kSweepSizes[] = {10, 25, 50, 100, 250, 500};
constexpr int kSweepLayers = 4;

struct Job {
  std::string key;  // case/shading/ssaaN
  std::size_t caseIndex;
  bool phong;
  int ssaa;  // Samples per axis (2 = SSAA 4).
};

std::vector<BenchCase> MakeCases(bool quick) {
  std::vector<BenchCase> cases;
  const double aspect = static_cast<double>(kWidth) / kHeight;
  {
    BenchCase c{"sphere_130k", UvSphere({0, 0, 0}, 1.0, 360, 181), {}, false};
    c.camera = FrameMesh(c.mesh, aspect);
    cases.push_back(std::move(c));
  }
  if (!quick) {
    BenchCase c{"spheres_8x8_2M", SphereGrid(), {}, false};
    c.camera = FrameMesh(c.mesh, aspect);
    cases.push_back(std::move(c));
  }
  {
    auto teapot = Teapot(std::string(COONS_SHARED_DIR) + "/data/teapot/teapot32.bpt", 40);
    if (teapot.ok()) {
      BenchCase c{"teapot_100k", std::move(teapot).value(), {}, false};
      c.camera = FrameMesh(c.mesh, aspect);
      cases.push_back(std::move(c));
    } else {
      std::cerr << "teapot skipped: " << teapot.error().ToString() << "\n";
    }
  }
  for (int s : kSweepSizes) {
    BenchCase c{
        "sweep_" + std::to_string(s) + "px", SizeSweep(s, kWidth, kHeight, kSweepLayers), {}, true};
    c.camera.projection = render::Projection::kOrthographic;
    c.camera.eye = {kWidth / 2.0, kHeight / 2.0, 10.0};
    c.camera.center = {kWidth / 2.0, kHeight / 2.0, 0.0};
    c.camera.up = {0, 1, 0};
    c.camera.orthoHeight = kHeight;
    c.camera.nearPlane = 1.0;
    c.camera.farPlane = 20.0 + kSweepLayers;
    cases.push_back(std::move(c));
  }
  return cases;
}

std::vector<Job> MakeJobs(const std::vector<BenchCase>& cases) {
  std::vector<Job> jobs;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (cases[i].ortho2d) {
      jobs.push_back({cases[i].name + "/gouraud/ssaa1", i, false, 1});
      continue;
    }
    for (bool phong : {false, true})
      for (int ssaa : {1, 2})
        jobs.push_back({cases[i].name + (phong ? "/phong" : "/gouraud") + "/ssaa" +
                            std::to_string(ssaa * ssaa),
                        i, phong, ssaa});
  }
  return jobs;
}

render::Scene CoonsScene(const BenchCase& c, const Look& look) {
  render::Scene s;
  render::SceneObject o;
  o.mesh = std::make_shared<const kernel::Mesh>(c.mesh);
  o.material.baseColor = look.albedo;
  o.material.specular = look.specular;
  o.material.shininess = look.shininess;
  o.material.specularColor = {1, 1, 1};
  s.objects.push_back(std::move(o));
  s.lights = {render::DirectionalLight(look.lightDir)};
  s.ambientLight = look.ambient;
  s.camera = c.camera;
  return s;
}

std::string ImagePath(const std::string& dir, const std::string& key, const char* who) {
  std::string k = key;
  std::replace(k.begin(), k.end(), '/', '_');
  return dir + "/" + k + "_" + who + ".png";
}

int PeerChild(int frames, const std::string& images, bool quick) {
  const Look look;
  const auto cases = MakeCases(quick);
  std::string err;
  auto peer = OsMesaPeer::Create(kWidth, kHeight, err);
  if (!peer) {
    std::cerr << "llvmpipe: " << err << "\n";
    return 1;
  }
  std::size_t uploaded = SIZE_MAX;
  for (const Job& j : MakeJobs(cases)) {
    const BenchCase& c = cases[j.caseIndex];
    if (uploaded != j.caseIndex) {
      peer->Upload(render::ComputeCreaseNormals(c.mesh, look.creaseDegrees));
      uploaded = j.caseIndex;
    }
    peer->Draw(c.camera, look, j.phong, j.ssaa, true, c.ortho2d);  // Warm-up (shader JIT).
    double best = 1e30;
    for (int f = 0; f < frames; ++f)
      best = std::min(best, peer->Draw(c.camera, look, j.phong, j.ssaa, true, c.ortho2d));
    std::printf("R %s %.3f\n", j.key.c_str(), best);
    std::fflush(stdout);
    if (!images.empty() && !c.ortho2d)
      (void)io::WritePng(ImagePath(images, j.key, "llvmpipe"), peer->Frame());
  }
  return 0;
}

std::map<std::string, double> RunPeer(const std::string& self, int lpThreads, int frames,
                                      const std::string& images, bool quick) {
  std::map<std::string, double> out;
  std::string cmd = "LP_NUM_THREADS=" + std::to_string(lpThreads) + " '" + self +
                    "' --peer-child --frames " + std::to_string(frames) +
                    (images.empty() ? std::string() : " --images '" + images + "'") +
                    (quick ? " --quick" : "");
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char line[512];
  while (std::fgets(line, sizeof line, p)) {
    char key[256];
    double ms;
    if (std::sscanf(line, "R %255s %lf", key, &ms) == 2) out[key] = ms;
  }
  pclose(p);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 3, rounds = 2;
  std::string images = "bench_render_images";
  bool child = false, quick = false, coonsOnly = false;
  std::string filter;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--frames" && i + 1 < argc)
      frames = std::max(1, std::atoi(argv[++i]));
    else if (a == "--rounds" && i + 1 < argc)
      rounds = std::max(1, std::atoi(argv[++i]));
    else if (a == "--images" && i + 1 < argc)
      images = argv[++i];
    else if (a == "--peer-child")
      child = true;
    else if (a == "--quick")
      quick = true;
    else if (a == "--coons-only")
      coonsOnly = true;
    else if (a == "--filter" && i + 1 < argc)
      filter = argv[++i];
    else {
      std::cerr << "usage: bench_render_llvmpipe [--frames N] [--rounds R] [--images DIR] "
                   "[--quick] [--coons-only] [--filter SUBSTRING]\n";
      return 2;
    }
  }
  if (child) return PeerChild(frames, images, quick);
  if (!images.empty()) std::filesystem::create_directories(images);
  const std::string self = std::filesystem::canonical("/proc/self/exe").string();
  const Look look;
  const auto cases = MakeCases(quick);
  auto jobs = MakeJobs(cases);
  if (!filter.empty()) {
    jobs.erase(
        std::remove_if(jobs.begin(), jobs.end(),
                       [&](const Job& j) { return j.key.find(filter) == std::string::npos; }),
        jobs.end());
  }
  // Peer single-threaded (LP_NUM_THREADS=0: everything on the calling thread) for reference.
  std::map<int, std::map<std::string, double>> peer, coons;
  const auto peer0 =
      coonsOnly ? std::map<std::string, double>() : RunPeer(self, 0, frames, "", quick);
  // Rounds alternate the peer pass and the Coons pass and keep the best time of each, so
  // that load drifting on a shared machine does not favour one side.
  for (int round = 0; round < rounds; ++round)
    for (int threads : {1, 2}) {
      if (!coonsOnly) {
        for (const auto& [k, v] :
             RunPeer(self, threads, frames, threads == 1 && round == 0 ? images : "", quick)) {
          auto it = peer[threads].find(k);
          if (it == peer[threads].end() || v < it->second) peer[threads][k] = v;
        }
      }
      std::size_t prepared = SIZE_MAX;
      render::PreparedScene ps;
      render::Renderer renderer;  // Keeps its buffers between frames, as a GL context does.
      for (const Job& j : jobs) {
        const BenchCase& c = cases[j.caseIndex];
        if (prepared != j.caseIndex) {
          auto p = render::Prepare(CoonsScene(c, look), look.creaseDegrees);
          if (!p.ok()) {
            std::cerr << p.error().ToString() << "\n";
            return 3;
          }
          ps = *p;
          prepared = j.caseIndex;
        }
        render::RenderOptions o;
        o.width = kWidth;
        o.height = kHeight;
        o.shading = j.phong ? render::Shading::kPhong : render::Shading::kGouraud;
        o.ssaa = j.ssaa;
        o.threads = threads;
        double best = 1e30;
        kernel::Image last;
        for (int f = 0; f <= frames; ++f) {  // Frame 0 warms up, like the peer's.
          const auto t0 = std::chrono::steady_clock::now();
          Status st = renderer.RenderTo(ps, o, last);
          const auto t1 = std::chrono::steady_clock::now();
          if (!st.ok()) {
            std::cerr << st.error().ToString() << "\n";
            return 3;
          }
          if (f > 0)
            best = std::min(best, std::chrono::duration<double, std::milli>(t1 - t0).count());
        }
        auto it = coons[threads].find(j.key);
        if (it == coons[threads].end() || best < it->second) coons[threads][j.key] = best;
        if (threads == 1 && round == 0 && !images.empty() && !c.ortho2d)
          (void)io::WritePng(ImagePath(images, j.key, "coons"), last);
        std::fprintf(stderr, "%s threads %d: coons %.1f ms, llvmpipe %.1f ms\n", j.key.c_str(),
                     threads, best, peer[threads].count(j.key) ? peer[threads][j.key] : -1.0);
      }
    }
  std::printf(
      "| case | shading | SSAA | threads | Coons ms | llvmpipe ms | Coons fps / llvmpipe fps |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const Job& j : jobs) {
    if (cases[j.caseIndex].ortho2d) continue;
    for (int threads : {1, 2}) {
      const double c = coons[threads][j.key];
      const double p = peer[threads].count(j.key) ? peer[threads][j.key] : 0.0;
      std::printf("| %s | %s | %d | %d | %.1f | %.1f | %.2fx |\n", cases[j.caseIndex].name.c_str(),
                  j.phong ? "Phong" : "Gouraud", j.ssaa * j.ssaa, threads, c, p,
                  c > 0 ? p / c : 0.0);
    }
  }
  std::printf(
      "\nTriangle-size sweep (%d screen-filling layers drawn back to front, Gouraud, "
      "1920x1080):\n\n",
      kSweepLayers);
  std::printf(
      "| triangle px | threads | Coons Mtri/s | Coons Mpx/s | llvmpipe Mtri/s | llvmpipe Mpx/s | "
      "ratio |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const Job& j : jobs) {
    const BenchCase& bc = cases[j.caseIndex];
    if (!bc.ortho2d) continue;
    const double tris = static_cast<double>(bc.mesh.TriangleCount());
    const double px = static_cast<double>(kWidth) * kHeight * kSweepLayers;
    for (int threads : {1, 2}) {
      const double c = coons[threads][j.key];
      const double p = peer[threads].count(j.key) ? peer[threads][j.key] : 0.0;
      std::printf("| %s | %d | %.1f | %.0f | %.1f | %.0f | %.2fx |\n", bc.name.substr(6).c_str(),
                  threads, tris / c / 1e3, px / c / 1e3, p > 0 ? tris / p / 1e3 : 0.0,
                  p > 0 ? px / p / 1e3 : 0.0, c > 0 ? p / c : 0.0);
    }
  }
  std::printf("\nllvmpipe with LP_NUM_THREADS=0 (no rasterizer threads), ms:");
  for (const auto& [k, v] : peer0) std::printf(" %s=%.1f", k.c_str(), v);
  std::printf("\n");
  return 0;
}
