// 2D scenes timed through the Coons API: one ParseScene + csg::EvaluateShape per run (scene
// reading, 3D evaluation of projected solids, the 2D operations on Clipper's grid). Prints one
// tab-separated line per scene: name, median ms, runs, contours, vertices, area.
//
// Usage: bench_shapes [--list] [--only NAME] [--repeats N]
//   --list   prints "name<TAB>scene" for each scene (what compare_openscad.py runs OpenSCAD on)

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "coons/csg/evaluate.h"
#include "coons/io/scene_reader.h"

namespace {

struct Scene {
  const char* name;
  const char* text;
};

constexpr Scene kScenes[] = {
    {"projection_sphere_100k", "projection() rotate([10, 20, 0]) sphere(10, $fn = 320);"},
    {"projection_cut_sphere_100k",
     "projection(cut = true) rotate([10, 20, 0]) sphere(10, $fn = 320);"},
    {"projection_two_spheres",
     "projection() { sphere(10, $fn = 100); translate([8, 0, 3]) sphere(10, $fn = 100); }"},
    {"union_400_circles",
     "union() { for (i = [0:19], j = [0:19]) translate([i * 3, j * 3]) circle(2, $fn = 64); }"},
    {"difference_400_circles",
     "difference() { square(60); for (i = [0:19], j = [0:19]) translate([i * 3 + 1.5, j * 3 + "
     "1.5]) circle(1, $fn = 64); }"},
    {"offset_r_gear",
     "offset(r = 0.5, $fn = 64) polygon([for (i = [0:719]) (i % 2 == 0 ? 10 : 11) * [cos(i / 2), "
     "sin(i / 2)]]);"},
    {"minkowski_gear_circle",
     "minkowski() { polygon([for (i = [0:359]) (i % 2 == 0 ? 10 : 11) * [cos(i), sin(i)]]); "
     "circle(0.5, $fn = 64); }"},
};

// Milliseconds of one run, or a negative number for a scene that uses a module Coons does not
// have yet (printed as "unsupported").
double Run(const Scene& s, std::size_t& contours, std::size_t& vertices, double& area) {
  const auto t0 = std::chrono::steady_clock::now();
  auto scene = coons::io::ParseScene(s.text, std::string(s.name) + ".scad");
  if (!scene.ok() && scene.error().code() == coons::ErrorCode::kUnsupported) return -1.0;
  if (!scene.ok()) {
    std::fprintf(stderr, "%s: %s\n", s.name, scene.error().ToString().c_str());
    std::exit(1);
  }
  auto shape = coons::csg::EvaluateShape(scene->root);
  if (!shape.ok()) {
    std::fprintf(stderr, "%s: %s\n", s.name, shape.error().ToString().c_str());
    std::exit(1);
  }
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  contours = shape->region.outlines.size();
  vertices = shape->region.VertexCount();
  area = coons::kernel::Area(shape->region);
  return ms;
}

}  // namespace

int main(int argc, char** argv) {
  std::string only;
  int repeats = 5;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--list") {
      for (const Scene& s : kScenes) std::printf("%s\t%s\n", s.name, s.text);
      return 0;
    }
    if (a == "--only" && i + 1 < argc) {
      only = argv[++i];
    } else if (a == "--repeats" && i + 1 < argc) {
      repeats = std::max(1, std::atoi(argv[++i]));
    } else {
      std::fprintf(stderr, "usage: bench_shapes [--list] [--only NAME] [--repeats N]\n");
      return 2;
    }
  }
  std::printf("# name\tmedian_ms\truns\tcontours\tvertices\tarea\n");
  for (const Scene& s : kScenes) {
    if (!only.empty() && only != s.name) continue;
    std::vector<double> ms;
    std::size_t contours = 0, vertices = 0;
    double area = 0.0;
    for (int r = 0; r < repeats; ++r) ms.push_back(Run(s, contours, vertices, area));
    if (ms[0] < 0.0) {
      std::printf("%s\tunsupported\n", s.name);
      continue;
    }
    std::sort(ms.begin(), ms.end());
    std::printf("%s\t%.2f\t%d\t%zu\t%zu\t%.6f\n", s.name, ms[ms.size() / 2], repeats, contours,
                vertices, area);
  }
  return 0;
}
