#include "coons/io/png.h"

#include <png.h>

#include <cstring>
#include <vector>

#include "coons/io/atomic_file.h"

namespace coons::io {
namespace {

int ColorType(int channels) {
  switch (channels) {
    case 1:
      return PNG_COLOR_TYPE_GRAY;
    case 2:
      return PNG_COLOR_TYPE_GRAY_ALPHA;
    case 3:
      return PNG_COLOR_TYPE_RGB;
    case 4:
      return PNG_COLOR_TYPE_RGBA;
  }
  return -1;
}

Status CheckShape(int w, int h, int c, std::size_t size) {
  if (w <= 0 || h <= 0 || w > 1 << 20 || h > 1 << 20)
    return MakeError(
        ErrorCode::kInvalidArgument,
        "PNG size must be positive (got " + std::to_string(w) + "x" + std::to_string(h) + ")");
  if (ColorType(c) < 0)
    return MakeError(ErrorCode::kInvalidArgument,
                     "PNG channel count must be 1-4 (got " + std::to_string(c) + ")");
  if (size != static_cast<std::size_t>(w) * h * c)
    return MakeError(ErrorCode::kInvalidArgument, "pixel buffer has " + std::to_string(size) +
                                                      " values, expected " +
                                                      std::to_string(std::size_t(w) * h * c));
  return {};
}

// libpng reports errors by longjmp; everything it touches here is plain data, so no C++
// destructors are skipped between setjmp and the error.
Result<std::string> Encode(int w, int h, int c, int depth, const unsigned char* rows,
                           std::size_t rowBytes) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png) return MakeError(ErrorCode::kInternal, "png_create_write_struct failed");
  png_infop info = png_create_info_struct(png);
  std::string out;
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return MakeError(ErrorCode::kInternal, "PNG encoding failed");
  }
  png_set_write_fn(
      png, &out,
      [](png_structp p, png_bytep data, png_size_t n) {
        static_cast<std::string*>(png_get_io_ptr(p))->append(reinterpret_cast<char*>(data), n);
      },
      [](png_structp) {});
  png_set_IHDR(png, info, w, h, depth, ColorType(c), PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_write_info(png, info);
  if (depth == 16) png_set_swap(png);  // our buffer is host (little-endian) order
  for (int y = 0; y < h; ++y) png_write_row(png, rows + y * rowBytes);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

}  // namespace

Result<std::string> EncodePng(const kernel::Image& image) {
  COONS_RETURN_IF_ERROR(CheckShape(image.width, image.height, image.channels, image.pixels.size()));
  return Encode(image.width, image.height, image.channels, 8, image.pixels.data(),
                static_cast<std::size_t>(image.width) * image.channels);
}

Status WritePng(const std::string& path, const kernel::Image& image) {
  COONS_ASSIGN_OR_RETURN(std::string bytes, EncodePng(image));
  return WriteFileAtomically(path, [&](std::ostream& os) -> Status {
    os.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return {};
  });
}

Status WritePng16(const std::string& path, const kernel::Image16& image) {
  COONS_RETURN_IF_ERROR(CheckShape(image.width, image.height, image.channels, image.pixels.size()));
  COONS_ASSIGN_OR_RETURN(std::string bytes,
                         Encode(image.width, image.height, image.channels, 16,
                                reinterpret_cast<const unsigned char*>(image.pixels.data()),
                                static_cast<std::size_t>(image.width) * image.channels * 2));
  return WriteFileAtomically(path, [&](std::ostream& os) -> Status {
    os.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return {};
  });
}

Result<kernel::Image> DecodePng(const std::string& bytes, const std::string& name) {
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&img, bytes.data(), bytes.size())) {
    return MakeError(ErrorCode::kParse, "'" + name + "' is not a valid PNG: " + img.message);
  }
  // Keep the file's channel layout, expanded to 8 bits per channel.
  int channels = PNG_IMAGE_SAMPLE_CHANNELS(img.format);
  img.format = channels == 1   ? PNG_FORMAT_GRAY
               : channels == 2 ? PNG_FORMAT_GA
               : channels == 3 ? PNG_FORMAT_RGB
                               : PNG_FORMAT_RGBA;
  if (img.width == 0 || img.height == 0 || img.width > (1u << 20) || img.height > (1u << 20)) {
    png_image_free(&img);
    return MakeError(ErrorCode::kParse, "'" + name + "' has an unsupported PNG size");
  }
  kernel::Image out(static_cast<int>(img.width), static_cast<int>(img.height), channels);
  if (!png_image_finish_read(&img, nullptr, out.pixels.data(), 0, nullptr)) {
    std::string msg = img.message;
    png_image_free(&img);
    return MakeError(ErrorCode::kParse, "'" + name + "' is a corrupt PNG: " + msg);
  }
  return out;
}

Result<kernel::Image> ReadPng(const std::string& path) {
  COONS_ASSIGN_OR_RETURN(std::string bytes, ReadFile(path));
  return DecodePng(bytes, path);
}

}  // namespace coons::io
