#include "coons/io/png.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "coons/io/atomic_file.h"

namespace coons::io {
namespace {

TEST(Png, RoundTripIsLossless) {
  kernel::Image img(7, 5, 4);
  for (std::size_t i = 0; i < img.pixels.size(); ++i)
    img.pixels[i] = static_cast<std::uint8_t>(i * 37);
  auto bytes = EncodePng(img);
  ASSERT_TRUE(bytes.ok());
  EXPECT_EQ(bytes->substr(1, 3), "PNG");
  auto back = DecodePng(*bytes, "mem");
  ASSERT_TRUE(back.ok()) << back.error().ToString();
  EXPECT_EQ(back->width, 7);
  EXPECT_EQ(back->height, 5);
  EXPECT_EQ(back->channels, 4);
  EXPECT_EQ(back->pixels, img.pixels);
}

TEST(Png, RgbAndSixteenBitFiles) {
  auto dir = std::filesystem::temp_directory_path();
  kernel::Image rgb(3, 2, 3);
  rgb.At(2, 1, 0) = 255;
  std::string p8 = (dir / "coons_png_test_rgb.png").string();
  ASSERT_TRUE(WritePng(p8, rgb).ok());
  auto back = ReadPng(p8);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->channels, 3);
  EXPECT_EQ(back->At(2, 1, 0), 255);
  kernel::Image16 deep(2, 2, 1);
  deep.pixels = {0, 256, 65535, 1000};
  std::string p16 = (dir / "coons_png_test_16.png").string();
  ASSERT_TRUE(WritePng16(p16, deep).ok());
  auto grey = ReadPng(p16);  // reading converts to 8 bits
  ASSERT_TRUE(grey.ok());
  EXPECT_EQ(grey->At(0, 1, 0), 255);
  EXPECT_EQ(grey->At(1, 0, 0), 1);
}

TEST(Png, BadInput) {
  kernel::Image wrong(2, 2, 4);
  wrong.pixels.resize(3);
  EXPECT_EQ(EncodePng(wrong).error().code(), ErrorCode::kInvalidArgument);
  kernel::Image five(1, 1, 5);
  EXPECT_EQ(EncodePng(five).error().code(), ErrorCode::kInvalidArgument);
  EXPECT_EQ(DecodePng("not a png at all", "x.png").error().code(), ErrorCode::kParse);
  EXPECT_EQ(ReadPng("/nonexistent.png").error().code(), ErrorCode::kIo);
}

}  // namespace
}  // namespace coons::io
