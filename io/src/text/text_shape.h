#pragma once
// text(): a string's glyph outlines as a region, laid out and flattened as OpenSCAD 2021.01's
// FreetypeRenderer and DrawingCallback do (private to io).

#include <cstddef>
#include <string>
#include <vector>

#include "coons/kernel/region2.h"
#include "coons/kernel/result.h"
#include "coons/tessellate/fragments.h"
#include "font_catalog.h"

namespace coons::io::text {

/// text()'s parameters after OpenSCAD's defaults (text(), size 10, spacing 1, language "en",
/// halign "left", valign "baseline"); direction and script as DetectTextProperties gives them.
struct TextSpec {
  std::string text;
  double size = 10.0;
  std::string font;
  std::string direction;
  std::string language = "en";
  std::string script;
  std::string halign = "left";
  std::string valign = "baseline";
  double spacing = 1.0;
  tessellate::Fragments fragments;
};

/// Points per Bezier segment of a glyph outline: max(floor(n / 8) + 1, 2) for the n fragments
/// of a circle of radius `size` (OpenSCAD: "the curved segments of most fonts are relatively
/// short").
int CurveSegments(double size, const tessellate::Fragments& fragments);

/// Most vertices one text() may make (a $fn of 1e9 would otherwise flatten every curve into
/// 1.25e8 points).
inline constexpr std::size_t kMaxTextVertices = std::size_t{1} << 24;

/// The region and OpenSCAD's warnings on the way ("Unknown value for the halign parameter
/// ...", "Could not load glyph ...").
struct TextOutput {
  kernel::Region2 region;  ///< as given (even-odd), one outline per glyph contour
  /// Per glyph (that has outlines), the index of its first outline in `region`.
  std::vector<std::size_t> glyphStarts;
  std::vector<std::string> warnings;
};

/// OpenSCAD's result: the union of the glyphs, each glyph's outlines read by the non-zero
/// rule (csg::Sanitize, csg::Combine). Errors: those of Sanitize and Combine.
Result<kernel::Region2> UnionOfGlyphs(const TextOutput& text);

/// Lays out shaped glyphs: halign/valign offsets from the advances and grid-fitted boxes,
/// advances scaled by `spec.spacing`, Bezier steps flattened into `segments` points each,
/// everything scaled by `spec.size`. An outline's closing vertex (equal to its first) is
/// dropped, and outlines of fewer than 3 vertices. Errors: kLimitExceeded past
/// kMaxTextVertices.
Result<TextOutput> LayOutText(const ShapedText& shaped, const TextSpec& spec, int segments);

/// Shapes `spec.text` with `fonts` and lays it out (LayOutText with CurveSegments). Errors:
/// those of FontCatalog::Shape and LayOutText.
Result<TextOutput> TextRegion(FontCatalog& fonts, const TextSpec& spec);

}  // namespace coons::io::text
