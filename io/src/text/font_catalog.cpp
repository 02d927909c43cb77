#include "font_catalog.h"

#include <fontconfig/fontconfig.h>
#include <ft2build.h>
#include <hb-ft.h>
#include <hb.h>

#include <algorithm>
#include <cstring>
#include <map>

#include FT_FREETYPE_H
#include FT_GLYPH_H
#include FT_OUTLINE_H
#include FT_TRUETYPE_IDS_H

#include "../scad/utf8.h"

namespace coons::io::text {
namespace {

// OpenSCAD renders every glyph at this FreeType character height (26.6 units at 100 dpi) and
// divides outline coordinates by it; placements are divided by 1.024e5 instead (OpenSCAD's
// "unscale", kept for compatibility with its earlier releases).
constexpr double kScale = 1e5;
constexpr double kUnscale = 1.0 / 1.024e5;
constexpr const char* kDefaultFont = "Liberation Sans:style=Regular";

// OpenSCAD passes text.c_str() and strlen() to HarfBuzz: the string ends at its first NUL.
std::string_view UpToNul(std::string_view s) { return s.substr(0, s.find('\0')); }

std::string Trimmed(std::string_view s) {
  const auto space = [](char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
  };
  while (!s.empty() && space(s.front())) s.remove_prefix(1);
  while (!s.empty() && space(s.back())) s.remove_suffix(1);
  return std::string(s);
}

bool IgnoredScript(hb_script_t s) {
  return s == HB_SCRIPT_COMMON || s == HB_SCRIPT_INHERITED || s == HB_SCRIPT_UNKNOWN ||
         s == HB_SCRIPT_INVALID;
}

kernel::Vec2 Scaled(const FT_Vector* v) {
  return kernel::Vec2(static_cast<double>(v->x) / kScale, static_cast<double>(v->y) / kScale);
}

int MoveTo(const FT_Vector* to, void* user) {
  static_cast<std::vector<OutlineStep>*>(user)->push_back(
      {OutlineStep::Kind::kMove, {Scaled(to), {}, {}}});
  return 0;
}
int LineTo(const FT_Vector* to, void* user) {
  static_cast<std::vector<OutlineStep>*>(user)->push_back(
      {OutlineStep::Kind::kLine, {Scaled(to), {}, {}}});
  return 0;
}
int ConicTo(const FT_Vector* c, const FT_Vector* to, void* user) {
  static_cast<std::vector<OutlineStep>*>(user)->push_back(
      {OutlineStep::Kind::kConic, {Scaled(c), Scaled(to), {}}});
  return 0;
}
int CubicTo(const FT_Vector* c1, const FT_Vector* c2, const FT_Vector* to, void* user) {
  static_cast<std::vector<OutlineStep>*>(user)->push_back(
      {OutlineStep::Kind::kCubic, {Scaled(c1), Scaled(c2), Scaled(to)}});
  return 0;
}

struct FaceDeleter {
  void operator()(FT_FaceRec_* f) const { FT_Done_Face(f); }
};
using FacePtr = std::unique_ptr<FT_FaceRec_, FaceDeleter>;

struct PatternDeleter {
  void operator()(FcPattern* p) const { FcPatternDestroy(p); }
};
using PatternPtr = std::unique_ptr<FcPattern, PatternDeleter>;

bool TryCharmap(FT_Face face, int platform, int encoding) {
  for (int i = 0; i < face->num_charmaps; ++i) {
    FT_CharMap m = face->charmaps[i];
    if (m->platform_id == platform && (encoding < 0 || m->encoding_id == encoding) &&
        FT_Set_Charmap(face, m) == 0)
      return true;
  }
  return false;
}

// Symbol fonts (Webdings) put their glyphs at U+F000 + the character code.
bool WindowsSymbolFont(FT_Face face) {
  if (!face->charmap || face->charmap->platform_id != TT_PLATFORM_MICROSOFT ||
      face->charmap->encoding_id != TT_MS_ID_SYMBOL_CS)
    return false;
  FT_UInt glyph = 0;
  const FT_ULong code = FT_Get_First_Char(face, &glyph);
  return glyph != 0 && code >= 0xf000;
}

}  // namespace

TextProperties DetectTextProperties(std::string_view text, std::string_view script,
                                    std::string_view direction) {
  const std::string scriptName(script), directionName(direction);
  hb_script_t s = hb_script_from_string(scriptName.c_str(), -1);
  if (s == HB_SCRIPT_INVALID) {
    // Before shaping, the buffer's glyph infos hold the code points (invalid UTF-8 read as
    // HarfBuzz reads it).
    const std::string_view t = UpToNul(text);
    hb_buffer_t* buf = hb_buffer_create();
    hb_buffer_add_utf8(buf, t.data(), static_cast<int>(t.size()), 0, static_cast<int>(t.size()));
    unsigned int count = 0;
    const hb_glyph_info_t* info = hb_buffer_get_glyph_infos(buf, &count);
    hb_unicode_funcs_t* funcs = hb_unicode_funcs_get_default();
    for (unsigned int i = 0; i < count; ++i) {
      const hb_script_t cs = hb_unicode_script(funcs, info[i].codepoint);
      if (IgnoredScript(cs)) continue;
      if (s == HB_SCRIPT_INVALID)
        s = cs;
      else if (s != cs && s != HB_SCRIPT_UNKNOWN)
        s = HB_SCRIPT_UNKNOWN;
    }
    hb_buffer_destroy(buf);
  }
  TextProperties out;
  out.script = scriptName;  // kept as given when it names no script (OpenSCAD's set_script)
  if (!IgnoredScript(s)) {
    char tag[5] = {0};
    hb_tag_to_string(hb_script_to_iso15924_tag(s), tag);
    out.script = tag;
  }
  hb_direction_t d = hb_direction_from_string(directionName.c_str(), -1);
  if (d == HB_DIRECTION_INVALID) d = hb_script_get_horizontal_direction(s);
  out.direction = hb_direction_to_string(d);
  return out;
}

struct FontCatalog::Impl {
  FcConfig* config = nullptr;
  FT_Library library = nullptr;
  bool tried = false;
  struct Face {
    FacePtr face;
    bool symbol = false;
  };
  std::map<std::string, Face, std::less<>> faces;  // by trimmed font name

  ~Impl() {
    faces.clear();  // before the library that owns them
    if (library) FT_Done_FreeType(library);
    if (config) FcConfigDestroy(config);
  }

  Result<void> Init() {
    if (!tried) {
      tried = true;
      config = FcInitLoadConfigAndFonts();
      if (config && FT_Init_FreeType(&library) != 0) library = nullptr;
    }
    if (!config)
      return MakeError(ErrorCode::kIo,
                       "can't initialize fontconfig library, text() objects will not be rendered");
    if (!library)
      return MakeError(ErrorCode::kIo,
                       "can't initialize freetype library, text() objects will not be rendered");
    return {};
  }

  // OpenSCAD's find_face_fontconfig: fontconfig's best match for the name among scalable
  // outline fonts, with a Unicode character map when the face has one.
  Result<Face*> Find(const std::string& name) {
    if (auto it = faces.find(name); it != faces.end()) return &it->second;
    const std::string lookup = name.empty() ? kDefaultFont : name;
    PatternPtr pattern(FcNameParse(reinterpret_cast<const FcChar8*>(lookup.c_str())));
    if (!pattern) return MakeError(ErrorCode::kIo, "no font matches \"" + lookup + "\"");
    FcPatternAddBool(pattern.get(), FC_OUTLINE, FcTrue);
    FcPatternAddBool(pattern.get(), FC_SCALABLE, FcTrue);
    FcConfigSubstitute(config, pattern.get(), FcMatchPattern);
    FcDefaultSubstitute(pattern.get());
    FcResult result = FcResultNoMatch;
    PatternPtr match(FcFontMatch(config, pattern.get(), &result));
    FcChar8* file = nullptr;
    int index = 0;
    if (!match || FcPatternGetString(match.get(), FC_FILE, 0, &file) != FcResultMatch ||
        FcPatternGetInteger(match.get(), FC_INDEX, 0, &index) != FcResultMatch)
      return MakeError(ErrorCode::kIo, "no font matches \"" + lookup + "\"");
    FT_Face raw = nullptr;
    if (FT_New_Face(library, reinterpret_cast<const char*>(file), index, &raw) != 0 || !raw)
      return MakeError(ErrorCode::kIo, std::string("can't load font file '") +
                                           reinterpret_cast<const char*>(file) + "' for \"" +
                                           lookup + "\"");
    Face f{FacePtr(raw), false};
    if (FT_Select_Charmap(raw, FT_ENCODING_UNICODE) != 0) {
      (void)(TryCharmap(raw, TT_PLATFORM_MICROSOFT, TT_MS_ID_UNICODE_CS) ||
             TryCharmap(raw, TT_PLATFORM_ISO, TT_ISO_ID_10646) ||
             TryCharmap(raw, TT_PLATFORM_APPLE_UNICODE, -1) ||
             TryCharmap(raw, TT_PLATFORM_MICROSOFT, TT_MS_ID_SYMBOL_CS) ||
             TryCharmap(raw, TT_PLATFORM_MACINTOSH, TT_MAC_ID_ROMAN) ||
             TryCharmap(raw, TT_PLATFORM_ISO, TT_ISO_ID_8859_1) ||
             TryCharmap(raw, TT_PLATFORM_ISO, TT_ISO_ID_7BIT_ASCII));
    }
    f.symbol = WindowsSymbolFont(raw);
    return &faces.emplace(name, std::move(f)).first->second;
  }
};

FontCatalog::FontCatalog() : impl_(std::make_unique<Impl>()) {}
FontCatalog::~FontCatalog() = default;

namespace {

// The string into the buffer; a symbol font's characters below U+0100 move to U+F000 + c
// (Microsoft's recommendation for symbol fonts, what OpenSCAD does).
void AddText(hb_buffer_t* buf, std::string_view text, bool symbol,
             std::vector<std::string>& warnings) {
  if (!symbol) {
    hb_buffer_add_utf8(buf, text.data(), static_cast<int>(text.size()), 0,
                       static_cast<int>(text.size()));
    return;
  }
  if (!scad::Utf8Valid(text)) {
    warnings.push_back("Ignoring text with invalid UTF-8 encoding: \"" + std::string(text) + "\"");
    return;
  }
  for (std::string_view ch : scad::Utf8Chars(text)) {
    char32_t c = scad::Utf8FirstCodePoint(ch);
    if (c < 0x100) c += 0xf000;
    const hb_codepoint_t cp = c;
    hb_buffer_add_codepoints(buf, &cp, 1, 0, 1);
  }
}

struct HbBuffer {
  hb_buffer_t* p = hb_buffer_create();
  ~HbBuffer() { hb_buffer_destroy(p); }
};
struct HbFont {
  hb_font_t* p;
  ~HbFont() { hb_font_destroy(p); }
};
struct FtGlyph {
  FT_Glyph p = nullptr;
  ~FtGlyph() {
    if (p) FT_Done_Glyph(p);
  }
};

}  // namespace

Result<ShapedText> FontCatalog::Shape(const ShapeRequest& request) {
  COONS_RETURN_IF_ERROR(impl_->Init());
  COONS_ASSIGN_OR_RETURN(Impl::Face * found, impl_->Find(Trimmed(request.font)));
  FT_Face face = found->face.get();
  if (FT_Set_Char_Size(face, 0, static_cast<FT_F26Dot6>(kScale), 100, 100) != 0)
    return MakeError(ErrorCode::kIo, "Can't set font size for font " + request.font);
  ShapedText out;
  out.family = face->family_name ? face->family_name : "";
  out.style = face->style_name ? face->style_name : "";
  const std::string_view text = UpToNul(request.text);

  HbFont font{hb_ft_font_create(face, nullptr)};
  HbBuffer buf;
  hb_buffer_set_direction(buf.p, hb_direction_from_string(request.direction.c_str(), -1));
  hb_buffer_set_script(buf.p, hb_script_from_string(request.script.c_str(), -1));
  hb_buffer_set_language(buf.p, hb_language_from_string(request.language.c_str(), -1));
  AddText(buf.p, text, found->symbol, out.warnings);
  hb_shape(font.p, buf.p, nullptr, 0);
  out.horizontal = HB_DIRECTION_IS_HORIZONTAL(hb_buffer_get_direction(buf.p));

  unsigned int count = 0;
  const hb_glyph_info_t* info = hb_buffer_get_glyph_infos(buf.p, &count);
  const hb_glyph_position_t* pos = hb_buffer_get_glyph_positions(buf.p, &count);
  FT_Outline_Funcs funcs{};
  funcs.move_to = MoveTo;
  funcs.line_to = LineTo;
  funcs.conic_to = ConicTo;
  funcs.cubic_to = CubicTo;
  for (unsigned int i = 0; i < count; ++i) {
    const FT_UInt index = info[i].codepoint;
    const std::string where = std::to_string(index) + " for char at index " + std::to_string(i) +
                              " in text '" + std::string(text) + "'";
    if (FT_Load_Glyph(face, index, FT_LOAD_DEFAULT) != 0) {
      out.warnings.push_back("Could not load glyph " + where);
      continue;
    }
    FtGlyph glyph;
    if (FT_Get_Glyph(face->glyph, &glyph.p) != 0) {
      out.warnings.push_back("Could not get glyph " + where);
      continue;
    }
    ShapedGlyph g;
    FT_BBox box;
    FT_Glyph_Get_CBox(glyph.p, FT_GLYPH_BBOX_GRIDFIT, &box);
    g.boxMin = kernel::Vec2(box.xMin * kUnscale, box.yMin * kUnscale);
    g.boxMax = kernel::Vec2(box.xMax * kUnscale, box.yMax * kUnscale);
    g.offset = kernel::Vec2(pos[i].x_offset * kUnscale, pos[i].y_offset * kUnscale);
    g.advance = kernel::Vec2(pos[i].x_advance * kUnscale, pos[i].y_advance * kUnscale);
    if (glyph.p->format == FT_GLYPH_FORMAT_OUTLINE) {
      FT_Outline outline = reinterpret_cast<FT_OutlineGlyph>(glyph.p)->outline;
      FT_Outline_Decompose(&outline, &funcs, &g.outline);
    }
    out.glyphs.push_back(std::move(g));
  }
  return out;
}

}  // namespace coons::io::text
