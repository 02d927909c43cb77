// SVG path data and the basic shapes, flattened as OpenSCAD 2021.01's libsvg flattens them.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <polyclipping/clipper.hpp>

#include "coons/kernel/math.h"
#include "svg_shapes.h"

namespace coons::io::svg {
namespace {

using kernel::CosDegrees;
using kernel::SinDegrees;
using kernel::Vec2;

double Atan2Degrees(double y, double x) {
  const double degs = std::atan2(y, x) * 180.0 / 3.14159265358979323846;
  const double whole = std::round(degs);
  return std::fabs(degs - whole) < 3.0e-14 ? whole : degs;
}

double VectorAngle(double ux, double uy, double vx, double vy) {
  double angle = Atan2Degrees(vy, vx) - Atan2Degrees(uy, ux);
  return angle < 0 ? angle + 360 : angle;
}

void ArcTo(Polyline& path, double x1, double y1, double rx, double ry, double x2, double y2,
           double angle, bool large, bool sweep) {
  if (rx == 0 || ry == 0) {  // the SVG rule; libsvg divides by zero
    path.emplace_back(x2, y2);
    return;
  }
  const double c = CosDegrees(angle), s = SinDegrees(angle);
  const double dx = (x1 - x2) / 2, dy = (y1 - y2) / 2;
  const double x1_ = c * dx + s * dy, y1_ = -s * dx + c * dy;
  const double d = (x1_ * x1_) / (rx * rx) + (y1_ * y1_) / (ry * ry);
  if (d > 1) {
    rx = std::fabs(std::sqrt(d) * rx);
    ry = std::fabs(std::sqrt(d) * ry);
  }
  double t1 = rx * rx * ry * ry - rx * rx * y1_ * y1_ - ry * ry * x1_ * x1_;
  const double t2 = rx * rx * y1_ * y1_ + ry * ry * x1_ * x1_;
  if (t1 < 0) t1 = 0;
  double t3 = t2 > 0 ? std::sqrt(t1 / t2) : 0.0;
  if (large == sweep) t3 = -t3;
  const double cx_ = t3 * rx * y1_ / ry, cy_ = t3 * -ry * x1_ / rx;
  const double cx = c * cx_ - s * cy_ + (x1 + x2) / 2.0;
  const double cy = s * cx_ + c * cy_ + (y1 + y2) / 2.0;
  const double ux = (x1_ - cx_) / rx, uy = (y1_ - cy_) / ry;
  const double vx = (-x1_ - cx_) / rx, vy = (-y1_ - cy_) / ry;
  const double theta = VectorAngle(1, 0, ux, uy);
  double delta = VectorAngle(ux, uy, vx, vy);
  if (!sweep) delta -= 360;
  if (!std::isfinite(delta)) return;
  const int steps = static_cast<int>(std::fabs(delta) * 10.0 / 180 + 4);
  for (int a = 0; a <= steps; ++a) {
    const double phi = theta + delta * a / steps;
    const double xx = c * CosDegrees(phi) * rx - s * SinDegrees(phi) * ry;
    const double yy = s * CosDegrees(phi) * rx + c * SinDegrees(phi) * ry;
    path.emplace_back(xx + cx, yy + cy);
  }
}

void Quadratic(Polyline& path, Vec2 p0, Vec2 c1, Vec2 p1) {
  for (int i = 1; i <= 20; ++i) {
    const double a = i * (1.0 / 20.0);
    const double u = 1.0 - a;
    path.push_back(p0 * std::pow(u, 2) + c1 * (2 * std::pow(u, 1) * a) + p1 * (a * a));
  }
}

void Cubic(Polyline& path, Vec2 p0, Vec2 c1, Vec2 c2, Vec2 p1) {
  for (int i = 1; i <= 20; ++i) {
    const double a = i * (1.0 / 20.0);
    const double u = 1.0 - a;
    path.push_back(p0 * std::pow(u, 3) + c1 * (3 * std::pow(u, 2) * a) +
                   c2 * (3 * std::pow(u, 1) * a * a) + p1 * (a * a * a));
  }
}

bool IsOpen(const Polyline& p) { return glm::length(p.front() - p.back()) > 0.1; }

// libsvg's tokens: ' ' and ',' (and here all whitespace) separate; command letters and '-'
// are tokens of their own; "1.5.5" is "1.5", ".5".
std::vector<std::string> Tokens(const std::string& d) {
  static const std::string kCommands = "-zmlcqahvstZMLCQAHVST";
  std::vector<std::string> raw;
  std::string cur;
  auto flush = [&] {
    if (!cur.empty()) raw.push_back(cur);
    cur.clear();
  };
  for (char ch : d) {
    if (ch == ' ' || ch == ',' || ch == '\t' || ch == '\n' || ch == '\r' || ch == '\f') {
      flush();
    } else if (kCommands.find(ch) != std::string::npos) {
      flush();
      raw.emplace_back(1, ch);
    } else {
      cur += ch;
    }
  }
  flush();
  std::vector<std::string> out;
  for (const std::string& t : raw) {
    std::size_t dots = 0;
    for (char ch : t) dots += ch == '.';
    if (dots < 2) {
      out.push_back(t);
      continue;
    }
    // split at each dot after the first: "1.5.5" -> "1.5", ".5" (libsvg's split_dots)
    std::string text;
    bool dotSeen = false;
    std::size_t i = 0;
    while (i < t.size()) {
      if (t[i] == '.') {
        text += '.';
        dotSeen = true;
        ++i;
        continue;
      }
      std::size_t j = t.find('.', i);
      if (j == std::string::npos) j = t.size();
      text += t.substr(i, j - i);
      i = j;
      if (dotSeen) {
        out.push_back(text);
        text.clear();
      }
    }
  }
  return out;
}

}  // namespace

double ParseNumber(const std::string& text) {
  std::string_view s(text);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && p == s.data() + s.size() && !s.empty() ? v : 0.0;
}

void StrokeInto(std::vector<Polyline>& out, const Polyline& line, const Stroke& stroke) {
  ClipperLib::Path path;
  for (const Vec2& v : line) {
    // beyond this Clipper refuses the coordinates (its range check throws)
    if (!(std::fabs(v.x) < 1e14) || !(std::fabs(v.y) < 1e14)) return;
    path << ClipperLib::IntPoint(static_cast<ClipperLib::cInt>(v.x * 10000),
                                 static_cast<ClipperLib::cInt>(v.y * 10000));
  }
  const ClipperLib::EndType ends[] = {ClipperLib::etOpenButt, ClipperLib::etOpenRound,
                                      ClipperLib::etOpenSquare};
  const ClipperLib::JoinType joins[] = {ClipperLib::jtMiter, ClipperLib::jtRound,
                                        ClipperLib::jtSquare};
  ClipperLib::Paths result;
  try {
    ClipperLib::ClipperOffset co;
    // Round joins and caps take about pi / acos(1 - tolerance / delta) points each; past a
    // budget of 10^7 points for the polyline the tolerance grows (Clipper's default 0.25 for
    // every drawing OpenSCAD can stroke in reasonable time).
    if (stroke.join == 1 || stroke.cap == 1) {
      const double delta = stroke.width * 5000.0;
      const double budget = 1e7 / static_cast<double>(std::max<std::size_t>(line.size(), 1));
      double tolerance = 0.25;
      auto steps = [&](double t) {
        return 3.14159265358979323846 / std::acos(1 - std::min(t / delta, 1.0));
      };
      while (steps(tolerance) > budget && tolerance < delta) tolerance *= 4;
      co.ArcTolerance = tolerance;
    }
    co.AddPath(path, joins[stroke.join], ends[stroke.cap]);
    co.Execute(result, stroke.width * 5000.0);
  } catch (...) {  // Clipper's range errors: nothing to draw
    return;
  }
  for (const ClipperLib::Path& p : result) {
    if (p.empty()) continue;
    Polyline poly;
    for (const ClipperLib::IntPoint& q : p) poly.emplace_back(q.X / 10000.0, q.Y / 10000.0);
    poly.push_back(poly.front());
    out.push_back(std::move(poly));
  }
}

std::vector<Polyline> PathPolylines(const std::string& d, const Stroke& stroke) {
  std::vector<Polyline> list(1);
  double x = 0, y = 0, xx = 0, yy = 0, rx = 0, ry = 0, cx1 = 0, cy1 = 0, cx2 = 0, cy2 = 0;
  double angle = 0;
  bool large = false, sweep = false, lastCubic = false, lastQuad = false;
  bool negate = false, closed = false;
  char cmd = ' ';
  int point = 0;
  std::string exp;
  auto endCurve = [&](bool cubic, bool quad) {
    x = xx;
    y = yy;
    point = -1;
    lastCubic = cubic;
    lastQuad = quad;
  };
  for (const std::string& v : Tokens(d)) {
    double p = 0;
    if (v.size() == 1 && std::string("-zmlcqahvstZMLCQAHVST").find(v[0]) != std::string::npos) {
      if (v[0] == '-') {
        negate = true;
        continue;
      }
      point = -1;
      cmd = v[0];
    } else {
      if (v.back() == 'e' || v.back() == 'E') {  // "1e" "-" "5": the exponent follows
        exp = negate ? "-" + v : v;
        negate = false;
        continue;
      }
      if (exp.empty()) {
        p = ParseNumber(v);
        p = negate ? -p : p;
      } else {
        p = ParseNumber(exp + (negate ? "-" : "") + v);
        exp.clear();
      }
      negate = false;
    }
    const bool rel = cmd >= 'a' && cmd <= 'z';
    switch (cmd) {
      case 'a':
      case 'A':
        switch (point) {
          case 0:
            rx = std::fabs(p);
            break;
          case 1:
            ry = std::fabs(p);
            break;
          case 2:
            angle = p;
            break;
          case 3:
            large = p > 0.5;
            break;
          case 4:
            sweep = p > 0.5;
            break;
          case 5:
            xx = rel ? x + p : p;
            break;
          case 6:
            yy = rel ? y + p : p;
            ArcTo(list.back(), x, y, rx, ry, xx, yy, angle, large, sweep);
            endCurve(false, false);
            break;
        }
        break;
      case 'l':
      case 'L':
        if (point == 0) xx = rel ? x + p : p;
        if (point == 1) {
          yy = rel ? y + p : p;
          list.back().emplace_back(xx, yy);
          endCurve(false, false);
        }
        break;
      case 'c':
      case 'C':
        switch (point) {
          case 0:
            cx1 = p;
            break;
          case 1:
            cy1 = p;
            break;
          case 2:
            cx2 = p;
            break;
          case 3:
            cy2 = p;
            break;
          case 4:
            xx = rel ? x + p : p;
            break;
          case 5:
            yy = rel ? y + p : p;
            if (rel) cx1 += x, cy1 += y, cx2 += x, cy2 += y;
            Cubic(list.back(), {x, y}, {cx1, cy1}, {cx2, cy2}, {xx, yy});
            endCurve(true, false);
            break;
        }
        break;
      case 's':
      case 'S':
        switch (point) {
          case 0:
            if (lastCubic) {
              cx1 = 2 * x - cx2;
              cy1 = 2 * y - cy2;
            } else {
              cx1 = x;
              cy1 = y;
            }
            cx2 = p;
            break;
          case 1:
            cy2 = p;
            break;
          case 2:
            xx = rel ? x + p : p;
            break;
          case 3:
            yy = rel ? y + p : p;
            if (rel) cx2 += x, cy2 += y;
            Cubic(list.back(), {x, y}, {cx1, cy1}, {cx2, cy2}, {xx, yy});
            endCurve(true, false);
            break;
        }
        break;
      case 'q':
      case 'Q':
        switch (point) {
          case 0:
            cx1 = p;
            break;
          case 1:
            cy1 = p;
            break;
          case 2:
            xx = rel ? x + p : p;
            break;
          case 3:
            yy = rel ? y + p : p;
            if (rel) cx1 += x, cy1 += y;
            Quadratic(list.back(), {x, y}, {cx1, cy1}, {xx, yy});
            endCurve(false, true);
            break;
        }
        break;
      case 't':
      case 'T':
        if (point == 0) {
          if (lastQuad) {
            cx1 = 2 * x - cx1;
            cy1 = 2 * y - cy1;
          } else {
            cx1 = x;
            cy1 = y;
          }
          xx = rel ? x + p : p;
        } else if (point == 1) {
          yy = rel ? y + p : p;
          Quadratic(list.back(), {x, y}, {cx1, cy1}, {xx, yy});
          endCurve(false, true);
        }
        break;
      case 'm':
      case 'M':
        if (point == 0) xx = rel ? x + p : p;
        if (point == 1) {
          yy = rel ? y + p : p;
          cmd = rel ? 'l' : 'L';
          if (!list.back().empty()) {
            if (IsOpen(list.back())) {
              Polyline open = std::move(list.back());
              list.pop_back();
              StrokeInto(list, open, stroke);
            }
            list.emplace_back();
          }
          list.back().emplace_back(xx, yy);
          endCurve(false, false);
        }
        break;
      case 'v':
      case 'V':
      case 'h':
      case 'H':
        if (point == 0) {
          double& coordinate = (cmd == 'v' || cmd == 'V') ? y : x;
          coordinate = rel ? coordinate + p : p;
          list.back().emplace_back(x, y);
          point = -1;
          lastCubic = lastQuad = false;
        }
        break;
      case 'z':
      case 'Z':
        if (!list.back().empty()) {
          const Vec2 first = list.back().front();
          list.back().push_back(first);
          x = first.x;
          y = first.y;
        }
        list.emplace_back();
        closed = true;
        lastCubic = lastQuad = false;
        break;
      default:
        break;
    }
    ++point;
  }
  while (!list.empty() && list.back().empty()) list.pop_back();
  if (!closed && !list.empty() && IsOpen(list.back())) {
    Polyline open = std::move(list.back());
    list.pop_back();
    StrokeInto(list, open, stroke);
  }
  return list;
}

namespace {

// libsvg's draw_ellipse: 40 points from 9 degrees, x by sine and y by cosine.
Polyline Ellipse(double x, double y, double rx, double ry) {
  Polyline path;
  for (int i = 1; i <= 40; ++i) {
    const double a = i * 360.0 / 40;
    path.emplace_back(rx * SinDegrees(a) + x, ry * CosDegrees(a) + y);
  }
  return path;
}

Polyline PointList(const std::string& text) {
  Polyline path;
  std::string cur;
  double x = 0;
  bool first = true;
  auto take = [&] {
    if (cur.empty()) return;
    const double p = ParseNumber(cur);
    cur.clear();
    if (first)
      x = p;
    else
      path.emplace_back(x, p);
    first = !first;
  };
  for (char ch : text) {
    if (ch == ' ' || ch == ',' || ch == '\t' || ch == '\n' || ch == '\r')
      take();
    else
      cur += ch;
  }
  take();
  return path;
}

// boost::format's %1%: six significant digits, as libsvg writes a rounded rect's path.
std::string G(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

std::vector<Polyline> ElementPolylines(const std::string& name, const Attributes& attrs) {
  auto get = [&](const char* key) {
    auto it = attrs.find(key);
    return it == attrs.end() ? 0.0 : ParseNumber(it->second);
  };
  const Stroke stroke = StrokeOf(attrs);
  std::vector<Polyline> out;
  if (name == "path") {
    auto it = attrs.find("d");
    if (it != attrs.end()) out = PathPolylines(it->second, stroke);
  } else if (name == "rect") {
    const double x = get("x"), y = get("y"), w = get("width"), h = get("height");
    double rx = get("rx"), ry = get("ry");
    const bool hasRx = !(std::fabs(rx) < 1e-8), hasRy = !(std::fabs(ry) < 1e-8);
    if (hasRx || hasRy) {
      if (!hasRx)
        rx = ry;
      else if (!hasRy)
        ry = rx;
      rx = std::min(rx, w / 2);
      ry = std::min(ry, h / 2);
      const std::string r = G(rx) + "," + G(ry) + " 0 0,1 ";
      const std::string d = "M " + G(x + rx) + "," + G(y) + " H " + G(x + w - rx) + " A " + r +
                            G(x + w) + "," + G(y + ry) + " V " + G(y + h - ry) + " A " + r +
                            G(x + w - rx) + "," + G(y + h) + " H " + G(x + rx) + " A " + r + G(x) +
                            "," + G(y + h - ry) + " V " + G(y + ry) + " A " + r + G(x + rx) + "," +
                            G(y) + " z";
      out = PathPolylines(d, stroke);
    } else {
      out.push_back({{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}, {x, y}});
    }
  } else if (name == "circle") {
    out.push_back(Ellipse(get("cx"), get("cy"), get("r"), get("r")));
  } else if (name == "ellipse") {
    out.push_back(Ellipse(get("cx"), get("cy"), get("rx"), get("ry")));
  } else if (name == "polygon" || name == "polyline") {
    auto it = attrs.find("points");
    Polyline path = PointList(it == attrs.end() ? "" : it->second);
    if (name == "polygon") {
      if (!path.empty()) path.push_back(path.front());
      out.push_back(std::move(path));
    } else {
      StrokeInto(out, path, stroke);
    }
  } else if (name == "line") {
    StrokeInto(out, {{get("x1"), get("y1")}, {get("x2"), get("y2")}}, stroke);
  }
  return out;
}

Stroke StrokeOf(const Attributes& attrs) {
  auto value = [&](const std::string& key) -> std::string {
    auto it = attrs.find(key);
    if (it != attrs.end() && !it->second.empty()) return it->second;
    auto st = attrs.find("style");
    if (st == attrs.end()) return "";
    // style="a:b;c:d", entries with exactly one ':' (libsvg's get_style)
    std::size_t start = 0;
    const std::string& s = st->second;
    while (start <= s.size()) {
      std::size_t end = s.find(';', start);
      if (end == std::string::npos) end = s.size();
      const std::string entry = s.substr(start, end - start);
      const std::size_t colon = entry.find(':');
      if (colon != std::string::npos && entry.find(':', colon + 1) == std::string::npos &&
          entry.substr(0, colon) == key)
        return entry.substr(colon + 1);
      start = end + 1;
    }
    return "";
  };
  Stroke s;
  const double w = ParseNumber(value("stroke-width"));
  // libsvg's default below 0.01; capped so that the offset stays in Clipper's range.
  s.width = !(w >= 0.01) ? 1 : std::min(w, 1e6);
  const std::string cap = value("stroke-linecap");
  s.cap = cap == "butt" ? 0 : cap == "round" ? 1 : 2;
  const std::string join = value("stroke-linejoin");
  s.join = join == "bevel" ? 2 : join == "round" ? 1 : 0;
  return s;
}

}  // namespace coons::io::svg
