// SVG import as OpenSCAD 2021.01's libsvg (elements, transforms) and import_svg (page units,
// viewBox, the y flip); the shapes themselves are drawn in svg_path.cpp.
#include <libxml/xmlreader.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

#include "coons/io/atomic_file.h"
#include "coons/io/svg.h"
#include "coons/kernel/format.h"
#include "svg_shapes.h"

namespace coons::io {
namespace {

using kernel::Vec2;

// (x, y) -> (a x + c y + e, b x + d y + f), SVG's matrix(a, b, c, d, e, f).
struct Affine {
  double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;
  Vec2 Apply(Vec2 p) const { return {a * p.x + c * p.y + e, b * p.x + d * p.y + f}; }
  Affine operator*(const Affine& o) const {  // this after o
    return {a * o.a + c * o.b, b * o.a + d * o.b,     a * o.c + c * o.d,
            b * o.c + d * o.d, a * o.e + c * o.f + e, b * o.e + d * o.f + f};
  }
};

// The transform attribute as libsvg reads it: matrix, translate, scale, rotate, skewX,
// skewY in order (the first applied last); ill-formed items are ignored.
Affine ParseTransform(const std::string& text) {
  std::string t = text;
  const std::pair<const char*, const char*> names[] = {{"matrix", "m"}, {"translate", "t"},
                                                       {"scale", "s"},  {"rotate", "r"},
                                                       {"skewX", "x"},  {"skewY", "y"}};
  for (const auto& [from, to] : names)
    for (std::size_t at = t.find(from); at != std::string::npos; at = t.find(from, at))
      t.replace(at, std::string(from).size(), to);
  std::vector<std::pair<char, std::vector<double>>> ops;
  std::string cur;
  auto flush = [&] {
    if (!cur.empty() && !ops.empty()) ops.back().second.push_back(svg::ParseNumber(cur));
    cur.clear();
  };
  for (char ch : t) {
    if (ch == ' ' || ch == ',' || ch == '(' || ch == ')' || ch == '\t' || ch == '\n' ||
        ch == '\r') {
      flush();
    } else if (std::string("mtsrxy").find(ch) != std::string::npos) {
      flush();
      ops.push_back({ch, {}});
    } else {
      cur += ch;
    }
  }
  flush();
  Affine m;
  for (const auto& [op, args] : ops) {
    const std::size_t n = args.size();
    Affine s;
    if (op == 'm' && n == 6) {
      s = {args[0], args[1], args[2], args[3], args[4], args[5]};
    } else if (op == 't' && (n == 1 || n == 2)) {
      s.e = args[0];
      s.f = n > 1 ? args[1] : 0;
    } else if (op == 's' && (n == 1 || n == 2)) {
      s.a = args[0];
      s.d = n > 1 ? args[1] : args[0];
    } else if (op == 'r' && (n == 1 || n == 3)) {
      const double c = kernel::CosDegrees(args[0]), sn = kernel::SinDegrees(args[0]);
      const Affine r{c, sn, -sn, c, 0, 0};
      if (n == 3) {
        const Affine to{1, 0, 0, 1, args[1], args[2]}, back{1, 0, 0, 1, -args[1], -args[2]};
        s = to * r * back;
      } else {
        s = r;
      }
    } else if (op == 'x' && n == 1) {
      s.c = std::tan(args[0] * 3.14159265358979323846 / 180.0);
    } else if (op == 'y' && n == 1) {
      s.b = std::tan(args[0] * 3.14159265358979323846 / 180.0);
    }
    m = m * s;
  }
  return m;
}

enum class Unit { kUndefined, kNone, kPx, kPt, kPc, kIn, kCm, kMm, kOther };
struct Length {
  double number = 0;
  Unit unit = Unit::kUndefined;
};

std::string_view TrimSpaces(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

Length ParseLength(const std::string& text) {
  std::string_view s = TrimSpaces(text);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || s.empty()) return {};
  const std::string_view unit = TrimSpaces(s.substr(static_cast<std::size_t>(p - s.data())));
  const std::pair<std::string_view, Unit> units[] = {
      {"", Unit::kNone},    {"px", Unit::kPx},  {"pt", Unit::kPt}, {"pc", Unit::kPc},
      {"in", Unit::kIn},    {"cm", Unit::kCm},  {"mm", Unit::kMm}, {"em", Unit::kOther},
      {"ex", Unit::kOther}, {"%", Unit::kOther}};
  for (const auto& [name, u] : units)
    if (unit == name) return {v, u};
  return {};
}

struct ViewBox {
  double x = 0, y = 0, width = 0, height = 0;
  bool valid = false;
};

ViewBox ParseViewBox(const std::string& text) {
  std::string t = text;
  std::replace(t.begin(), t.end(), ',', ' ');
  std::istringstream in(t);
  std::vector<double> v;
  std::string word;
  while (in >> word) {
    std::string_view w(word);
    if (!w.empty() && w.front() == '+') w.remove_prefix(1);
    double x = 0;
    auto [p, ec] = std::from_chars(w.data(), w.data() + w.size(), x);
    if (ec != std::errc() || p != w.data() + w.size()) return {};
    v.push_back(x);
  }
  if (v.size() != 4 || !(v[2] >= 0) || !(v[3] >= 0)) return {};
  return {v[0], v[1], v[2], v[3], true};
}

enum class Align { kNone, kMin, kMid, kMax };
struct Alignment {
  Align x = Align::kMid, y = Align::kMid;
  bool meet = true;
};

Alignment ParseAlignment(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  Alignment out;
  std::size_t i = 0;
  if (i < words.size() && words[i] == "defer") ++i;
  if (i >= words.size()) return out;
  const std::string& a = words[i];
  auto part = [](std::string_view s) {
    return s == "Min" ? Align::kMin : s == "Mid" ? Align::kMid : Align::kMax;
  };
  if (a == "none") {
    out.x = out.y = Align::kNone;
  } else if (a.size() == 8 && a[0] == 'x' && a[4] == 'Y') {
    const std::string_view xs = std::string_view(a).substr(1, 3);
    const std::string_view ys = std::string_view(a).substr(5, 3);
    const auto ok = [](std::string_view s) { return s == "Min" || s == "Mid" || s == "Max"; };
    if (!ok(xs) || !ok(ys)) return Alignment{};
    out.x = part(xs);
    out.y = part(ys);
  } else {
    return Alignment{};
  }
  if (++i < words.size()) {
    if (words[i] != "meet" && words[i] != "slice") return Alignment{};
    out.meet = words[i] == "meet";
  }
  return i + 1 >= words.size() ? out : Alignment{};
}

constexpr double kInchToMm = 25.4;

double ToMm(const Length& l, double viewbox, bool viewboxValid, double dpi) {
  switch (l.unit) {
    case Unit::kNone:
      return kInchToMm * l.number / dpi;
    case Unit::kPx:
      return kInchToMm * l.number / 96.0;
    case Unit::kPt:
      return kInchToMm * l.number / 72.0;
    case Unit::kPc:
      return kInchToMm * l.number / 6.0;
    case Unit::kIn:
      return kInchToMm * l.number;
    case Unit::kCm:
      return 10 * l.number;
    case Unit::kMm:
      return l.number;
    // no width/height but a viewBox: the viewBox at the dpi (older Illustrator files)
    case Unit::kUndefined:
      return viewboxValid ? kInchToMm * viewbox / dpi : 0.0;
    default:
      return viewboxValid ? viewbox : 0.0;
  }
}

double AlignOffset(Align a, double pageMm, double scale, double viewbox) {
  if (a == Align::kMid) return pageMm / 2.0 - scale * viewbox / 2.0;
  if (a == Align::kMax) return pageMm - scale * viewbox;
  return 0.0;
}

// One element in document order: a page (<svg>) or a drawn shape (its paths transformed).
struct Element {
  bool page = false;
  Length width, height;
  ViewBox viewBox;
  Alignment alignment;
  std::vector<svg::Polyline> paths;
  int line = 0;
};

struct XmlErrors {
  std::string message;
  int line = 0;
};

void OnXmlError(void* user, xmlErrorPtr error) {
  auto* e = static_cast<XmlErrors*>(user);
  if (!e->message.empty() || error == nullptr || error->level < XML_ERR_ERROR) return;
  e->message = error->message ? error->message : "malformed XML";
  while (!e->message.empty() && (e->message.back() == '\n' || e->message.back() == ' '))
    e->message.pop_back();
  e->line = error->line;
}

std::string Str(const xmlChar* s) { return s ? reinterpret_cast<const char*>(s) : ""; }

bool IsShapeName(const std::string& n) {
  return n == "path" || n == "rect" || n == "circle" || n == "ellipse" || n == "line" ||
         n == "polyline" || n == "polygon";
}
bool IsContainer(const std::string& n) {
  return n == "svg" || n == "g" || n == "text" || n == "tspan";
}

Result<std::vector<Element>> ReadElements(std::string_view text, const std::string& name) {
  if (text.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    return MakeError(ErrorCode::kLimitExceeded, "SVG file is over 2 GiB").At(FileLoc{name, 0, 0});
  XmlErrors errors;
  xmlTextReaderPtr reader = xmlReaderForMemory(text.data(), static_cast<int>(text.size()), nullptr,
                                               nullptr, XML_PARSE_NONET);
  if (reader == nullptr)
    return MakeError(ErrorCode::kParse, "not an XML document").At(FileLoc{name, 1, 0});
  xmlTextReaderSetStructuredErrorHandler(reader, OnXmlError, &errors);
  std::vector<Element> out;
  std::vector<Affine> stack;  // cumulative transforms of the open containers
  bool inDefs = false;
  int ret = 0;
  while ((ret = xmlTextReaderRead(reader)) == 1) {
    const int type = xmlTextReaderNodeType(reader);
    const std::string n = Str(xmlTextReaderConstName(reader));
    bool end = type == XML_READER_TYPE_END_ELEMENT;
    if (type == XML_READER_TYPE_ELEMENT) {
      const bool empty = xmlTextReaderIsEmptyElement(reader) == 1;
      if (n == "defs") inDefs = true;
      if (!inDefs && (IsShapeName(n) || IsContainer(n))) {
        svg::Attributes attrs;
        Element el;
        el.line = xmlTextReaderGetParserLineNumber(reader);
        while (xmlTextReaderMoveToNextAttribute(reader) == 1)
          attrs[Str(xmlTextReaderConstName(reader))] = Str(xmlTextReaderConstValue(reader));
        xmlTextReaderMoveToElement(reader);
        // The outermost element has no parent: its own transform is not applied (libsvg).
        const Affine xf =
            stack.empty() ? Affine{} : stack.back() * ParseTransform(attrs["transform"]);
        if (n == "svg") {
          el.page = true;
          el.width = ParseLength(attrs["width"]);
          el.height = ParseLength(attrs["height"]);
          el.viewBox = ParseViewBox(attrs["viewBox"]);
          el.alignment = ParseAlignment(attrs["preserveAspectRatio"]);
        } else {
          el.paths = svg::ElementPolylines(n, attrs);
          for (auto& p : el.paths)
            for (Vec2& v : p) v = xf.Apply(v);
        }
        if (IsContainer(n)) stack.push_back(xf);
        out.push_back(std::move(el));
      }
      end = empty;
    }
    if (end) {
      if (n == "defs") inDefs = false;
      // libsvg pops g, text and tspan; a nested <svg> stays open.
      if (!inDefs && (n == "g" || n == "text" || n == "tspan") && !stack.empty()) stack.pop_back();
    }
  }
  xmlFreeTextReader(reader);
  // As libsvg, only an error that stops the reader fails the import (namespace errors such
  // as an undeclared xlink: prefix are reported by libxml2 but recovered from).
  if (ret != 0)
    return MakeError(ErrorCode::kParse, errors.message.empty() ? "malformed XML" : errors.message)
        .At(FileLoc{name, errors.line, 0});
  return out;
}

}  // namespace

Result<SvgImport> ParseSvg(std::string_view text, const std::string& nameForErrors,
                           const SvgReadOptions& options) {
  if (!(options.dpi >= 0.001) || !std::isfinite(options.dpi))
    return MakeError(ErrorCode::kInvalidArgument,
                     "SVG dpi must be >= 0.001 (got " + kernel::FormatNumber(options.dpi) + ")");
  COONS_ASSIGN_OR_RETURN(std::vector<Element> elements, ReadElements(text, nameForErrors));
  double heightMm = 0.0;
  Vec2 scale(1.0, 1.0), align(0.0, 0.0), viewbox(0.0, 0.0);
  Vec2 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  // As import_svg: each page (re)sets the scale; the box grows with the scale at that point.
  for (const Element& el : elements) {
    if (el.page) {
      const ViewBox& vb = el.viewBox;
      const double widthMm = ToMm(el.width, vb.width, vb.valid, options.dpi);
      heightMm = ToMm(el.height, vb.height, vb.valid, options.dpi);
      if (vb.valid) {
        viewbox = {vb.x, vb.y};
        scale = {widthMm / vb.width, heightMm / vb.height};
        if (el.alignment.x != Align::kNone) {
          const double s =
              el.alignment.meet ? std::min(scale.x, scale.y) : std::max(scale.x, scale.y);
          scale = {s, s};
          align = {AlignOffset(el.alignment.x, widthMm, s, vb.width),
                   AlignOffset(el.alignment.y, heightMm, s, vb.height)};
        }
      }
    }
    for (const auto& p : el.paths)
      for (const Vec2& v : p) {
        const Vec2 q(scale.x * v.x, scale.y * v.y);
        lo = glm::min(lo, q);
        hi = glm::max(hi, q);
      }
  }
  const bool any = lo.x <= hi.x;
  const double cx = options.center ? (any ? (lo.x + hi.x) / 2 : 0.0) : -align.x;
  const double cy = options.center ? (any ? (lo.y + hi.y) / 2 : 0.0) : heightMm - align.y;
  SvgImport out;
  for (const Element& el : elements) {
    kernel::Region2 region;
    for (const auto& p : el.paths) {
      kernel::Outline2 outline;
      for (const Vec2& v : p) {
        // import_svg's mapping, including its -viewbox.y - y
        const Vec2 q(scale.x * (-viewbox.x + v.x) - cx, scale.y * (-viewbox.y - v.y) + cy);
        if (!std::isfinite(q.x) || !std::isfinite(q.y))
          return MakeError(ErrorCode::kParse, "a coordinate of this element is not finite")
              .At(FileLoc{nameForErrors, el.line, 0});
        outline.push_back(q);
      }
      if (outline.size() > 1 && outline.front() == outline.back()) outline.pop_back();
      if (outline.size() >= 3) region.outlines.push_back(std::move(outline));
    }
    if (!region.Empty()) out.shapes.push_back(std::move(region));
  }
  return out;
}

Result<SvgImport> ReadSvg(const std::string& path, const SvgReadOptions& options) {
  COONS_ASSIGN_OR_RETURN(std::string text, ReadFile(path));
  return ParseSvg(text, path, options);
}

}  // namespace coons::io
