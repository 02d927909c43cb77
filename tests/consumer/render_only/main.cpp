// Renders a square lit by ambient light only and checks two pixels: the square's colour in
// the middle, the background in a corner. Exit 0 when both are right.
#include <cstdio>
#include <memory>

#include "coons/render/renderer.h"

int main() {
  using namespace coons;
  auto square = std::make_shared<kernel::Mesh>();
  square->positions = {{-2, 0, -2}, {2, 0, -2}, {2, 0, 2}, {-2, 0, 2}};  // y = 0, facing the eye
  square->triangles = {{0, 1, 2}, {0, 2, 3}};
  render::Scene scene;
  render::SceneObject object;
  object.mesh = square;
  // Colour = ambientLight * ambient * baseColor = (1, 0, 0) in linear RGB: sRGB (255, 0, 0).
  object.material.baseColor = {1, 0, 0};
  object.material.diffuse = 0;
  object.material.twoSided = true;
  scene.objects.push_back(object);
  scene.ambientLight = {1, 1, 1};
  scene.camera.eye = {0, -10, 0};  // looking along +y at the origin; the square spans the view
  render::RenderOptions options;
  options.width = 64;
  options.height = 48;
  options.threads = 1;
  options.background = {0, 0, 1, 1};
  auto image = render::Render(scene, options);
  if (!image.ok()) return std::fprintf(stderr, "%s\n", image.error().ToString().c_str()), 1;
  auto pixel = [&](int x, int y) {
    return std::printf("(%d, %d, %d, %d)", image->At(x, y, 0), image->At(x, y, 1),
                       image->At(x, y, 2), image->At(x, y, 3));
  };
  std::printf("centre ");
  pixel(32, 24);
  std::printf(" corner ");
  pixel(0, 0);
  std::printf("\n");
  const bool centre = image->At(32, 24, 0) == 255 && image->At(32, 24, 1) == 0 &&
                      image->At(32, 24, 2) == 0 && image->At(32, 24, 3) == 255;
  const bool corner = image->At(0, 0, 0) == 0 && image->At(0, 0, 1) == 0 &&
                      image->At(0, 0, 2) == 255 && image->At(0, 0, 3) == 255;
  return centre && corner ? 0 : 1;
}
