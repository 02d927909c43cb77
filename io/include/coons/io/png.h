#pragma once
// PNG encoding and decoding (libpng).

#include <string>

#include "coons/kernel/image.h"
#include "coons/kernel/result.h"

namespace coons::io {

/// Writes an 8-bit image (1, 2, 3 or 4 channels: grey, grey+alpha, RGB, RGBA) as PNG,
/// atomically. Errors: kInvalidArgument for a bad size/channel count or a pixel buffer of the
/// wrong length; kIo when the file cannot be written.
Status WritePng(const std::string& path, const kernel::Image& image);
/// Writes a 16-bit image as PNG (same rules as WritePng).
Status WritePng16(const std::string& path, const kernel::Image16& image);

/// Reads a PNG. Palette, grey and 16-bit inputs are converted to 8-bit; the channel count of
/// the result is that of the file after palette expansion (1-4).
/// Errors: kIo if the file cannot be opened; kParse if it is not a valid PNG.
Result<kernel::Image> ReadPng(const std::string& path);

/// Encodes to / decodes from memory (same rules as the file versions).
Result<std::string> EncodePng(const kernel::Image& image);
Result<kernel::Image> DecodePng(const std::string& bytes, const std::string& nameForErrors);

}  // namespace coons::io
