#pragma once
// Fonts for text() (private to io): fontconfig finds a font by name, FreeType loads it and
// HarfBuzz shapes a string with it, as OpenSCAD 2021.01's FontCache and FreetypeRenderer do.
// What comes out is plain data (outline commands, glyph offsets and advances); the FreeType,
// HarfBuzz and fontconfig types stay in font_catalog.cpp.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "coons/kernel/math.h"
#include "coons/kernel/result.h"

namespace coons::io::text {

/// One step of a glyph outline, as FreeType's FT_Outline_Decompose reports it: move to p[0]
/// (starts a contour), line to p[0], quadratic Bezier (control p[0], end p[1]) or cubic
/// Bezier (controls p[0], p[1], end p[2]). Coordinates are OpenSCAD's: FreeType's 26.6 units
/// at its rendering size divided by 1e5 (so that size 1 text is about 1 unit tall).
struct OutlineStep {
  enum class Kind { kMove, kLine, kConic, kCubic };
  Kind kind = Kind::kMove;
  kernel::Vec2 p[3] = {};
};

/// A shaped glyph: its outline and HarfBuzz's placement, in OpenSCAD's layout units (26.6
/// units / 1.024e5, OpenSCAD's "unscale").
struct ShapedGlyph {
  std::vector<OutlineStep> outline;
  kernel::Vec2 offset{0.0};   ///< HarfBuzz x_offset, y_offset
  kernel::Vec2 advance{0.0};  ///< HarfBuzz x_advance, y_advance
  /// FreeType's grid-fitted control box of the outline (FT_GLYPH_BBOX_GRIDFIT).
  kernel::Vec2 boxMin{0.0}, boxMax{0.0};
};

/// What to shape: the string (UTF-8) and OpenSCAD's text() parameters as given (font name in
/// fontconfig's syntax, "Liberation Sans:style=Bold"; direction, language and script as
/// HarfBuzz reads them, empty for "detect").
struct ShapeRequest {
  std::string text;
  std::string font;
  std::string direction;
  std::string language = "en";
  std::string script;
};

/// The shaped string, in HarfBuzz's glyph order, and the warnings OpenSCAD prints on the way
/// ("Could not load glyph ...").
struct ShapedText {
  std::vector<ShapedGlyph> glyphs;
  bool horizontal = true;     ///< the buffer's direction is ltr or rtl
  std::string family, style;  ///< of the face fontconfig matched
  std::vector<std::string> warnings;
};

/// The script and direction OpenSCAD's detect_properties gives a string: the given script if
/// HarfBuzz reads it, else the one script of the string's characters (none when they have
/// none, e.g. digits, or several); the given direction if HarfBuzz reads it, else the script's
/// horizontal direction. Both as the .csg dump prints them ("Latn", "ltr"); `script` is the
/// given one (empty by default) when neither names a script.
struct TextProperties {
  std::string script;
  std::string direction;
};
TextProperties DetectTextProperties(std::string_view text, std::string_view script,
                                    std::string_view direction);

/// The fonts of one evaluation. Nothing is loaded until the first Shape(): then fontconfig's
/// configuration and font list, and FreeType, once; each face once per font name. Not
/// thread-safe: one evaluation uses it from one thread.
class FontCatalog {
 public:
  FontCatalog();
  ~FontCatalog();
  FontCatalog(const FontCatalog&) = delete;
  FontCatalog& operator=(const FontCatalog&) = delete;

  /// Shapes `request.text` with the face fontconfig matches for `request.font` (trimmed;
  /// empty means OpenSCAD's default, "Liberation Sans:style=Regular"). fontconfig always
  /// matches some installed font, so an unknown name gives its nearest match (what OpenSCAD
  /// does too). Errors: kIo when fontconfig or FreeType cannot be initialized or no font file
  /// can be loaded ("can't initialize fontconfig library, text() objects will not be
  /// rendered").
  Result<ShapedText> Shape(const ShapeRequest& request);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace coons::io::text
