#pragma once
// The scene module text() (private to io).

#include "../scad/builtins.h"

namespace coons::io::text {

/// text(text, size, font, direction, language, script, halign, valign, spacing, $fn, $fa,
/// $fs) as OpenSCAD 2021.01 instantiates and renders it: parameters of the wrong type take
/// their defaults silently (OpenSCAD's lookup_variable_with_default), the script and direction
/// are detected from the string when not given, and the instance dumps as OpenSCAD's .csg
/// does. Its geometry is a "text" shape leaf: UnionOfGlyphs of TextRegion (OpenSCAD's
/// result, sanitized), or TextRegion's outlines as given when the 2D booleans fail; fonts
/// are the call's catalog (a catalog of its own when the call has none). Warnings, at the call: an
/// unknown halign or valign, a glyph FreeType cannot load, fonts that cannot be initialized (the
/// text is then empty, as in OpenSCAD). Converting the instance fails with kLimitExceeded past
/// kMaxTextVertices.
Result<scad::InstancePtr> TextModule(scad::ModuleCall& call);

}  // namespace coons::io::text
