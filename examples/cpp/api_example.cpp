// The README's API example: build a CSG tree in C++, evaluate it exactly, write an OBJ.
#include <cstdio>

#include "coons/csg/evaluate.h"
#include "coons/io/mesh_writers.h"

int main(int argc, char** argv) {
  using namespace coons;
  auto tree =
      csg::Difference({csg::Cube({20, 20, 20}, /*center=*/true), csg::Sphere(13, {.fn = 96}),
                       csg::Rotate({90, 0, 0}, {csg::Cylinder(30, 5, 5, true)})});
  auto model = csg::Evaluate(tree);
  if (!model.ok()) return std::fprintf(stderr, "%s\n", model.error().ToString().c_str()), 1;
  Status written = io::WriteObj(argc > 1 ? argv[1] : "api_example.obj", model->mesh);
  if (!written.ok()) return std::fprintf(stderr, "%s\n", written.error().ToString().c_str()), 1;
  return 0;
}
