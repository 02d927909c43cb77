// The README's API example: build a CSG tree in C++, evaluate it exactly, write an OBJ.
// A 20 mm block with a 10 mm bore (a 64-sided cylinder) through it.
#include <cstdio>

#include "coons/csg/evaluate.h"
#include "coons/io/mesh_writers.h"
#include "coons/kernel/mesh_measures.h"

int main(int argc, char** argv) {
  using namespace coons;
  auto tree = csg::Difference(
      {csg::Cube({20, 20, 20}, /*center=*/true),
       csg::Rotate({90, 0, 0}, {csg::Cylinder(30, 5, 5, /*center=*/true, {.fn = 64})})});
  auto model = csg::Evaluate(tree);  // exact booleans, rounded once
  if (!model.ok()) return std::fprintf(stderr, "%s\n", model.error().ToString().c_str()), 1;
  const char* path = argc > 1 ? argv[1] : "api_example.obj";
  Status written = io::WriteObj(path, model->mesh);  // atomic: temp file, then rename
  if (!written.ok()) return std::fprintf(stderr, "%s\n", written.error().ToString().c_str()), 1;
  std::printf("wrote %s: %zu triangles, volume %.6f\n", path, model->mesh.triangles.size(),
              kernel::SignedVolume(model->mesh));
  return 0;
}
