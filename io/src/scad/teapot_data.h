#pragma once
// The Utah teapot's 32 bicubic Bezier patches (surfaces/data/teapot.bpt, compiled in by
// io/CMakeLists.txt through teapot_data.cpp.in) for the scene module teapot().

#include <string_view>

namespace coons::io::scad {

/// The BPT text of surfaces/data/teapot.bpt, byte for byte.
std::string_view TeapotBpt();

}  // namespace coons::io::scad
