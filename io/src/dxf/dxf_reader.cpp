// DXF import as OpenSCAD 2021.01's DxfData: entities to line segments on a snapping grid,
// segments joined into paths (dxf_paths.cpp), paths to a region as given.
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <unordered_map>

#include "coons/io/atomic_file.h"
#include "coons/io/dxf.h"
#include "coons/kernel/format.h"
#include "dxf_paths.h"

namespace coons::io {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string_view Trim(std::string_view s) {
  auto space = [](char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
  };
  while (!s.empty() && space(s.front())) s.remove_prefix(1);
  while (!s.empty() && space(s.back())) s.remove_suffix(1);
  return s;
}

// The group-code / value reader: one line each, trimmed, with the line number of the code.
class Lines {
 public:
  explicit Lines(std::string_view text) : text_(text) {}
  bool Next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos) end = text_.size();
    line = Trim(text_.substr(pos_, end - pos_));
    pos_ = end + 1;
    ++number_;
    return true;
  }
  int number() const { return number_; }
  bool AtEnd() const { return pos_ >= text_.size(); }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int number_ = 0;
};

bool ParseDouble(std::string_view s, double& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size() && !s.empty();
}

bool ParseInt(std::string_view s, int& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size() && !s.empty();
}

// One entity's group values, as DxfData keeps them (shared fields whatever the entity type).
struct Entity {
  std::string mode, layer, iddata;
  int flags = 0;  // group 70
  int line = 0;   // where the entity starts
  std::vector<double> xs, ys;
  double radius = 0, arcStart = 0, arcStop = 0, ellipseStart = 0, ellipseStop = 0;
};

class Reader {
 public:
  Reader(const std::string& name, const DxfReadOptions& o) : name_(name), o_(o) {}

  Result<DxfImport> Run(std::string_view text);

 private:
  Error ParseError(int line, std::string message) const {
    return MakeError(ErrorCode::kParse, std::move(message)).At(FileLoc{name_, line, 0});
  }
  Status Finish(const Entity& e);
  Status AddLine(double x1, double y1, double x2, double y2, int line);
  Status Reserve(double segments, const Entity& e);
  Status Flatten(const Entity& e);
  Status Insert(const Entity& e);

  const std::string& name_;
  const DxfReadOptions& o_;
  bool inEntities_ = false, inBlocks_ = false;
  std::string currentBlock_;
  const std::string* layer_ = nullptr;  // of the entity being finished
  std::size_t segments_ = 0;
  dxf::SegmentSet global_;
  std::unordered_map<std::string, std::vector<std::array<kernel::Vec2, 2>>> blocks_;
  std::map<std::string, int> unsupported_;
};

Status Reader::Reserve(double segments, const Entity& e) {
  if (!(segments <= static_cast<double>(o_.maxSegments - segments_)))
    return MakeError(ErrorCode::kLimitExceeded, e.mode + " makes more than " +
                                                    std::to_string(o_.maxSegments) +
                                                    " line segments in all")
        .At(FileLoc{name_, e.line, 0});
  return {};
}

// OpenSCAD's ADD_LINE: entities outside ENTITIES and BLOCKS, or on another layer, are
// dropped; global segments are snapped and kept, block segments kept raw for INSERT.
Status Reader::AddLine(double x1, double y1, double x2, double y2, int line) {
  if (!inEntities_ && !inBlocks_) return {};
  if (inEntities_ && !(o_.layer.empty() || o_.layer == *layer_)) return {};
  for (double v : {x1, y1, x2, y2})
    if (!std::isfinite(v) || std::fabs(v) > 1e15)
      return ParseError(line,
                        "coordinate " + kernel::FormatNumber(v) + " is not finite or beyond 1e15");
  if (++segments_ > o_.maxSegments)
    return MakeError(ErrorCode::kLimitExceeded,
                     "more than " + std::to_string(o_.maxSegments) + " line segments")
        .At(FileLoc{name_, line, 0});
  if (inEntities_) global_.Add({x1, y1}, {x2, y2});
  if (inBlocks_ && !currentBlock_.empty())
    blocks_[currentBlock_].push_back({kernel::Vec2(x1, y1), kernel::Vec2(x2, y2)});
  return {};
}

Status Reader::Flatten(const Entity& e) {
  if (e.mode == "CIRCLE") {
    const int n = tessellate::FragmentCount(e.radius, o_.fragments);
    COONS_RETURN_IF_ERROR(Reserve(n, e));
    const kernel::Vec2 c(e.xs[0], e.ys[0]);
    for (int i = 0; i < n; ++i) {
      const double a1 = 360.0 * i / n, a2 = 360.0 * (i + 1) / n;
      COONS_RETURN_IF_ERROR(AddLine(kernel::CosDegrees(a1) * e.radius + c.x,
                                    kernel::SinDegrees(a1) * e.radius + c.y,
                                    kernel::CosDegrees(a2) * e.radius + c.x,
                                    kernel::SinDegrees(a2) * e.radius + c.y, e.line));
    }
    return {};
  }
  if (e.mode == "ARC") {
    const kernel::Vec2 c(e.xs[0], e.ys[0]);
    int n = tessellate::FragmentCount(e.radius, o_.fragments);
    double start = e.arcStart, stop = e.arcStop;
    // beyond 1e9 adding 360 may not change the angle: the wrap-around would never end
    if (!(std::fabs(start) <= 1e9) || !(std::fabs(stop) <= 1e9) || start - stop > 3.6e5)
      return ParseError(e.line, "ARC angles " + kernel::FormatNumber(start) + " to " +
                                    kernel::FormatNumber(stop) + " are out of range");
    while (start > stop) stop += 360.0;
    const double angle = stop - start;
    const double count = std::ceil(n * angle / 360);
    COONS_RETURN_IF_ERROR(Reserve(count, e));
    n = static_cast<int>(count);
    for (int i = 0; i < n; ++i) {
      const double a1 = start + angle * i / n, a2 = start + angle * (i + 1) / n;
      COONS_RETURN_IF_ERROR(AddLine(kernel::CosDegrees(a1) * e.radius + c.x,
                                    kernel::SinDegrees(a1) * e.radius + c.y,
                                    kernel::CosDegrees(a2) * e.radius + c.x,
                                    kernel::SinDegrees(a2) * e.radius + c.y, e.line));
    }
    return {};
  }
  // ELLIPSE: center, major axis end (relative), ratio in group 40, angles in radians.
  double start = e.ellipseStart, stop = e.ellipseStop;
  if (!(std::fabs(start) <= 1e7) || !(std::fabs(stop) <= 1e7) || start - stop > 1e4)
    return ParseError(e.line, "ELLIPSE parameters " + kernel::FormatNumber(start) + " to " +
                                  kernel::FormatNumber(stop) + " are out of range");
  while (start > stop) stop += 2 * kPi;
  const kernel::Vec2 c(e.xs[0], e.ys[0]), ce(e.xs[1], e.ys[1]);
  const double major = std::sqrt(ce.x * ce.x + ce.y * ce.y);
  const double cosval = std::clamp(ce.x / major, -1.0, 1.0);
  double rot = std::acos(cosval);
  if (ce.y < 0.0) rot = 2 * kPi - rot;
  const double minor = major * e.radius;
  const double sweep = stop - start;
  const double count =
      std::ceil(tessellate::FragmentCount(major, o_.fragments) * sweep / (2 * kPi));
  COONS_RETURN_IF_ERROR(Reserve(count + 1, e));
  const int n = static_cast<int>(count);
  kernel::Vec2 p1(0.0, 0.0);
  for (int i = 0; i <= n; ++i) {
    const double a = start + sweep * i / n;
    const kernel::Vec2 p2(std::cos(a) * major, std::sin(a) * minor);
    const kernel::Vec2 q(std::cos(rot) * p2.x - std::sin(rot) * p2.y + c.x,
                         std::sin(rot) * p2.x + std::cos(rot) * p2.y + c.y);
    if (i > 0) COONS_RETURN_IF_ERROR(AddLine(p1.x, p1.y, q.x, q.y, e.line));
    p1 = q;
  }
  return {};
}

// INSERT: the block's segments scaled (41, 42), rotated (50), scaled by import's scale and
// moved to the insertion point.
Status Reader::Insert(const Entity& e) {
  auto it = blocks_.find(e.iddata);
  if (it == blocks_.end()) return {};
  COONS_RETURN_IF_ERROR(Reserve(static_cast<double>(it->second.size()), e));
  const double a = e.arcStart, sx = e.ellipseStart, sy = e.ellipseStop, s = o_.scale;
  const auto copy = it->second;  // a block may insert into itself
  for (const auto& seg : copy) {
    kernel::Vec2 p[2];
    for (int k = 0; k < 2; ++k) {
      const double lx = seg[k].x * sx, ly = seg[k].y * sy;
      p[k] = {(kernel::CosDegrees(a) * lx - kernel::SinDegrees(a) * ly) * s + e.xs[0],
              (kernel::SinDegrees(a) * lx + kernel::CosDegrees(a) * ly) * s + e.ys[0]};
    }
    COONS_RETURN_IF_ERROR(AddLine(p[0].x, p[0].y, p[1].x, p[1].y, e.line));
  }
  return {};
}

Status Reader::Finish(const Entity& e) {
  layer_ = &e.layer;
  const std::size_t points = std::min(e.xs.size(), e.ys.size());
  auto need = [&](std::size_t n) -> Status {
    if (points >= n) return {};
    return ParseError(e.line, e.mode + " needs " + std::to_string(n) + " point" +
                                  (n == 1 ? "" : "s") + " (got " + std::to_string(points) + ")");
  };
  const std::string& m = e.mode;
  if (m == "SECTION") {
    inEntities_ = e.iddata == "ENTITIES";
    inBlocks_ = e.iddata == "BLOCKS";
  } else if (m == "LINE") {
    COONS_RETURN_IF_ERROR(need(2));
    return AddLine(e.xs[0], e.ys[0], e.xs[1], e.ys[1], e.line);
  } else if (m == "LWPOLYLINE") {
    // OpenSCAD requires matching x and y counts; the shorter list is an error here.
    if (e.xs.size() != e.ys.size())
      return ParseError(e.line, "LWPOLYLINE has " + std::to_string(e.xs.size()) + " x values but " +
                                    std::to_string(e.ys.size()) + " y values");
    for (std::size_t i = 1; i < points; ++i)
      COONS_RETURN_IF_ERROR(AddLine(e.xs[i - 1], e.ys[i - 1], e.xs[i], e.ys[i], e.line));
    if ((e.flags & 1) && points > 0)
      COONS_RETURN_IF_ERROR(AddLine(e.xs[points - 1], e.ys[points - 1], e.xs[0], e.ys[0], e.line));
  } else if (m == "CIRCLE" || m == "ARC") {
    COONS_RETURN_IF_ERROR(need(1));
    return Flatten(e);
  } else if (m == "ELLIPSE") {
    COONS_RETURN_IF_ERROR(need(2));
    return Flatten(e);
  } else if (m == "INSERT") {
    COONS_RETURN_IF_ERROR(need(1));
    return Insert(e);
  } else if (m == "BLOCK") {
    currentBlock_ = e.iddata;
  } else if (m == "ENDBLK") {
    currentBlock_.clear();
  } else if (m == "DIMENSION" || m == "ENDSEC" || m.empty()) {
    // dimensions are data for dxf_dim(), not geometry
  } else if (inBlocks_ || (inEntities_ && (o_.layer.empty() || o_.layer == e.layer))) {
    ++unsupported_[m];
  }
  return {};
}

Result<DxfImport> Reader::Run(std::string_view text) {
  Lines lines(text);
  Entity e;
  std::string_view idText, data;
  while (lines.Next(idText)) {
    const int codeLine = lines.number();
    if (!lines.Next(data)) data = {};
    int id = 0;
    if (!ParseInt(idText, id)) {
      if (idText.empty() && lines.AtEnd()) break;  // trailing blank lines
      return ParseError(codeLine,
                        "group code '" + std::string(idText.substr(0, 40)) + "' is not an integer");
    }
    double v = 0;
    // The groups OpenSCAD reads as numbers.
    const bool numeric = (id >= 10 && id <= 16) || (id >= 20 && id <= 26) ||
                         (id >= 40 && id <= 42) || id == 50 || id == 51 || id == 70;
    if (numeric && !ParseDouble(data, v))
      return ParseError(codeLine + 1, "value '" + std::string(data.substr(0, 40)) + "' of group " +
                                          std::to_string(id) + " is not a number");
    const bool block = inBlocks_;
    switch (id) {
      case 0: {
        COONS_RETURN_IF_ERROR(Finish(e));
        e = Entity{};
        e.mode = std::string(data);
        e.line = codeLine;
        if (e.mode == "INSERT") e.ellipseStart = e.ellipseStop = 1.0;
        break;
      }
      case 2:
        e.iddata = std::string(data);
        break;
      case 8:
        e.layer = std::string(data);
        break;
      case 10:
      case 11:
        e.xs.push_back(block ? v : (v - o_.origin.x) * o_.scale);
        break;
      case 20:
      case 21:
        e.ys.push_back(block ? v : (v - o_.origin.y) * o_.scale);
        break;
      case 40:
        e.radius = block ? v : v * o_.scale;
        break;
      case 41:
        e.ellipseStart = v;
        break;
      case 42:
        e.ellipseStop = v;
        break;
      case 50:
        e.arcStart = v;
        break;
      case 51:
        e.arcStop = v;
        break;
      case 70:
        if (std::fabs(v) < 2147483647.0) e.flags = static_cast<int>(v);
        break;
      default:
        break;
    }
  }
  // The entity still open at the end is never finished, as in OpenSCAD (EOF ends it).
  DxfImport out;
  for (const auto& [mode, count] : unsupported_) {
    char hex[16];
    std::snprintf(hex, sizeof hex, "%x", count);
    std::string msg = "Unsupported DXF Entity '" + mode + "' (" + hex + ") in ";
    msg += o_.layer.empty() ? "\"" + name_ + "\"." : "layer '" + o_.layer + "' of " + name_;
    out.warnings.push_back(MakeError(ErrorCode::kUnsupported, std::move(msg)));
  }
  out.region = global_.ToRegion();
  return out;
}

}  // namespace

Result<DxfImport> ParseDxf(std::string_view text, const std::string& nameForErrors,
                           const DxfReadOptions& options) {
  if (!std::isfinite(options.scale) || !(options.scale > 0.0) || !std::isfinite(options.origin.x) ||
      !std::isfinite(options.origin.y))
    return MakeError(ErrorCode::kInvalidArgument,
                     "DXF scale must be finite and > 0 and origin finite (got scale " +
                         kernel::FormatNumber(options.scale) + ")");
  Reader reader(nameForErrors, options);
  return reader.Run(text);
}

Result<DxfImport> ReadDxf(const std::string& path, const DxfReadOptions& options) {
  COONS_ASSIGN_OR_RETURN(std::string text, ReadFile(path));
  return ParseDxf(text, path, options);
}

}  // namespace coons::io
