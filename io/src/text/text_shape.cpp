#include "text_shape.h"

#include <algorithm>
#include <cmath>

#include "coons/csg/region_booleans.h"

namespace coons::io::text {
namespace {

using kernel::Vec2;

double XOffset(const std::string& halign, double width, std::vector<std::string>& warnings) {
  if (halign == "right") return -width;
  if (halign == "center") return -width / 2.0;
  if (halign != "left")
    warnings.push_back(
        "Unknown value for the halign parameter (use \"left\", \"right\" or \"center\"): '" +
        halign + "'");
  return 0.0;
}

double YOffset(const std::string& valign, double ascend, double descend,
               std::vector<std::string>& warnings) {
  if (valign == "top") return -ascend;
  if (valign == "center") return descend / 2.0 - ascend / 2.0;
  if (valign == "bottom") return descend;
  if (valign != "baseline")
    warnings.push_back(
        "Unknown value for the valign parameter (use \"baseline\", \"bottom\", \"top\" or "
        "\"center\"): '" +
        valign + "'");
  return 0.0;
}

// OpenSCAD's DrawingCallback: one pen per glyph, vertices at size * (v + offset + advance).
class Pen {
 public:
  Pen(double size, int segments, kernel::Region2& out) : size_(size), n_(segments), out_(out) {}
  void StartGlyph(const Vec2& offset) { offset_ = offset; }
  void Advance(const Vec2& by) { advance_ += by; }
  void Step(const OutlineStep& s) {
    switch (s.kind) {
      case OutlineStep::Kind::kMove:
        Close();
        Add(s.p[0]);
        pen_ = s.p[0];
        break;
      case OutlineStep::Kind::kLine:
        Add(s.p[0]);
        pen_ = s.p[0];
        break;
      case OutlineStep::Kind::kConic:
        for (int i = 1; i <= n_; ++i) {
          const double a = i * (1.0 / static_cast<double>(n_));
          Add(pen_ * std::pow(1 - a, 2) + s.p[0] * 2.0 * std::pow(1 - a, 1) * a +
              s.p[1] * std::pow(a, 2));
        }
        pen_ = s.p[1];
        break;
      case OutlineStep::Kind::kCubic:
        for (int i = 1; i <= n_; ++i) {
          const double a = i * (1.0 / static_cast<double>(n_));
          Add(pen_ * std::pow(1 - a, 3) + s.p[0] * 3.0 * std::pow(1 - a, 2) * a +
              s.p[1] * 3.0 * std::pow(1 - a, 1) * std::pow(a, 2) + s.p[2] * std::pow(a, 3));
        }
        pen_ = s.p[2];
        break;
    }
  }
  // Ends the current outline: FreeType closes every contour back onto its first point, which
  // the region's implicit closing edge already is.
  void Close() {
    if (current_.size() > 1 && current_.back() == current_.front()) current_.pop_back();
    if (current_.size() >= 3) out_.outlines.push_back(std::move(current_));
    current_.clear();
  }

 private:
  void Add(const Vec2& v) { current_.push_back(size_ * (v + offset_ + advance_)); }

  double size_;
  int n_;
  kernel::Region2& out_;
  Vec2 pen_{0.0}, offset_{0.0}, advance_{0.0};
  kernel::Outline2 current_;
};

std::size_t VertexEstimate(const ShapedText& shaped, int segments) {
  std::size_t n = 0;
  for (const ShapedGlyph& g : shaped.glyphs)
    for (const OutlineStep& s : g.outline)
      n += (s.kind == OutlineStep::Kind::kMove || s.kind == OutlineStep::Kind::kLine)
               ? 1
               : static_cast<std::size_t>(segments);
  return n;
}

}  // namespace

int CurveSegments(double size, const tessellate::Fragments& fragments) {
  const int n = tessellate::FragmentCount(size, fragments);
  return std::max(n / 8 + 1, 2);
}

Result<TextOutput> LayOutText(const ShapedText& shaped, const TextSpec& spec, int segments) {
  segments = std::max(segments, 1);
  if (const std::size_t n = VertexEstimate(shaped, segments); n > kMaxTextVertices)
    return MakeError(ErrorCode::kLimitExceeded, "text() would make " + std::to_string(n) +
                                                    " vertices (" + std::to_string(segments) +
                                                    " per curve), more than the limit of " +
                                                    std::to_string(kMaxTextVertices));
  TextOutput out;
  double width = 0.0, ascend = 0.0, descend = 0.0;
  for (const ShapedGlyph& g : shaped.glyphs) {
    if (shaped.horizontal) {
      width += g.advance.x * spec.spacing;
      ascend = std::max(ascend, std::max(0.0, g.boxMax.y));
      descend = std::max(descend, std::max(0.0, -g.boxMin.y));
    } else {
      width = std::max(width, g.boxMax.x - g.boxMin.x);
      ascend += g.advance.y * spec.spacing;
    }
  }
  const double x = XOffset(spec.halign, width, out.warnings);
  const double y = YOffset(spec.valign, ascend, descend, out.warnings);
  Pen pen(spec.size, segments, out.region);
  for (const ShapedGlyph& g : shaped.glyphs) {
    const std::size_t start = out.region.outlines.size();
    pen.StartGlyph(Vec2(x + g.offset.x, y + g.offset.y));
    for (const OutlineStep& s : g.outline) pen.Step(s);
    pen.Close();
    if (out.region.outlines.size() > start) out.glyphStarts.push_back(start);
    pen.Advance(g.advance * spec.spacing);
  }
  return out;
}

Result<kernel::Region2> UnionOfGlyphs(const TextOutput& text) {
  std::vector<kernel::Region2> glyphs;
  const auto& all = text.region.outlines;
  for (std::size_t i = 0; i < text.glyphStarts.size(); ++i) {
    const std::size_t end = i + 1 < text.glyphStarts.size() ? text.glyphStarts[i + 1] : all.size();
    kernel::Region2 glyph;
    glyph.outlines.assign(all.begin() + static_cast<std::ptrdiff_t>(text.glyphStarts[i]),
                          all.begin() + static_cast<std::ptrdiff_t>(end));
    COONS_ASSIGN_OR_RETURN(kernel::Region2 clean, csg::Sanitize(glyph, csg::FillRule::kNonZero));
    glyphs.push_back(std::move(clean));
  }
  if (glyphs.empty()) {
    kernel::Region2 empty;
    empty.sanitized = true;
    return empty;
  }
  if (glyphs.size() == 1) return std::move(glyphs.front());
  return csg::Combine(csg::BooleanOp::kUnion, glyphs);
}

Result<TextOutput> TextRegion(FontCatalog& fonts, const TextSpec& spec) {
  ShapeRequest request{spec.text, spec.font, spec.direction, spec.language, spec.script};
  COONS_ASSIGN_OR_RETURN(ShapedText shaped, fonts.Shape(request));
  COONS_ASSIGN_OR_RETURN(TextOutput out,
                         LayOutText(shaped, spec, CurveSegments(spec.size, spec.fragments)));
  out.warnings.insert(out.warnings.begin(), shaped.warnings.begin(), shaped.warnings.end());
  return out;
}

}  // namespace coons::io::text
