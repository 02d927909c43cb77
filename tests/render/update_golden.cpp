// coons_update_golden [DIR]: renders every case of golden_cases.h and writes DIR/<name>.png
// (default: tests/render/golden in the source tree), printing for each how many pixels the
// golden comparison rule would flag against the previous file. Updating goldens is this
// separate command, never a mode of the tests: run it (or `make golden`) after an intended
// renderer change, look at the changed images, and commit them.
#include <cstdio>
#include <filesystem>
#include <string>

#include "coons/io/png.h"
#include "coons/render/renderer.h"
#include "golden_cases.h"

int main(int argc, char** argv) {
  using namespace coons;
  using namespace coons::render::testing;
  if (argc > 2 ||
      (argc == 2 && (std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help"))) {
    std::fprintf(argc == 2 ? stdout : stderr,
                 "Usage: coons_update_golden [DIR]\n"
                 "Renders the golden-image test cases and writes DIR/<name>.png (default %s).\n"
                 "Exit codes: 0 ok, 2 usage, 3 a render or a write failed.\n",
                 GoldenDir().string().c_str());
    return argc == 2 ? 0 : 2;
  }
  const std::filesystem::path dir = argc == 2 ? std::filesystem::path(argv[1]) : GoldenDir();
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  int failures = 0;
  for (const GoldenCase& c : GoldenCases()) {
    const std::filesystem::path path = dir / (c.name + ".png");
    auto img = render::Render(c.scene, c.options);
    if (!img.ok()) {
      std::fprintf(stderr, "%s: %s\n", c.name.c_str(), img.error().ToString().c_str());
      ++failures;
      continue;
    }
    std::string change = "new";
    if (std::filesystem::exists(path)) {
      auto old = io::ReadPng(path.string());
      if (old.ok() && old->width == img->width && old->height == img->height)
        change = std::to_string(CompareWithGolden(*old, *img).bad) + " pixels beyond tolerance";
      else
        change = "size or format changed";
    }
    coons::Status s = io::WritePng(path.string(), *img);
    if (!s.ok()) {
      std::fprintf(stderr, "%s: %s\n", path.string().c_str(), s.error().ToString().c_str());
      ++failures;
      continue;
    }
    std::printf("%s (%s)\n", path.string().c_str(), change.c_str());
  }
  return failures ? 3 : 0;
}
