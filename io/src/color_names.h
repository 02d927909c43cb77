#pragma once
// CSS/SVG colour names and #hex colours, as OpenSCAD's color() accepts them (private to io).

#include <optional>
#include <string>

#include "coons/kernel/math.h"

namespace coons::io {

/// RGBA (0..1) for a CSS/SVG colour name (case-insensitive), "transparent", or "#rgb",
/// "#rgba", "#rrggbb", "#rrggbbaa"; nullopt if unknown.
std::optional<kernel::Vec4> LookupColor(const std::string& name);

}  // namespace coons::io
