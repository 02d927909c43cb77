#include "text_module.h"

#include <memory>

#include "../scad/module_support.h"
#include "font_catalog.h"
#include "text_shape.h"

namespace coons::io::text {

using scad::DumpNumber;
using scad::DumpString;
using scad::ModuleArgs;

namespace {

// OpenSCAD's FreetypeRenderer::Params as the .csg dump prints them.
std::string DumpArgs(const TextSpec& spec, const scad::Discretizer& disc) {
  std::string t = "text = " + DumpString(spec.text) + ", size = " + DumpNumber(spec.size) +
                  ", spacing = " + DumpNumber(spec.spacing) + ", font = " + DumpString(spec.font) +
                  ", direction = " + DumpString(spec.direction) +
                  ", language = " + DumpString(spec.language);
  if (!spec.script.empty()) t += ", script = " + DumpString(spec.script);
  t += ", halign = " + DumpString(spec.halign) + ", valign = " + DumpString(spec.valign) + ", " +
       disc.Dump();
  return t;
}

}  // namespace

Result<scad::InstancePtr> TextModule(scad::ModuleCall& call) {
  scad::NoChildren(call);
  static constexpr std::string_view kParams[] = {"text", "size", "font"};
  static constexpr std::string_view kNamed[] = {"direction", "language", "script", "halign",
                                                "valign",    "spacing",  "em"};
  ModuleArgs a = scad::BindModuleArgs(call, kParams, kNamed);
  const scad::Discretizer disc = scad::ReadDiscretizer(call, a);
  auto str = [&](std::size_t i, const char* dflt) {
    return a[i].IsString() ? a[i].AsString() : std::string(dflt);
  };
  auto num = [&](std::size_t i, double dflt) { return a[i].IsNumber() ? a[i].AsNumber() : dflt; };
  TextSpec spec;
  spec.text = str(0, "");
  spec.size = num(1, 10.0);
  spec.font = str(2, "");
  spec.language = str(4, "en");
  spec.halign = str(6, "left");
  spec.valign = str(7, "baseline");
  spec.spacing = num(8, 1.0);
  spec.fragments = disc.fragments();
  const TextProperties detected = DetectTextProperties(spec.text, str(5, ""), str(3, ""));
  spec.script = detected.script;
  spec.direction = detected.direction;

  std::string t = DumpArgs(spec, disc);

  std::unique_ptr<FontCatalog> own;
  FontCatalog* fonts = call.fonts;
  if (!fonts) fonts = (own = std::make_unique<FontCatalog>()).get();
  Result<TextOutput> out = TextRegion(*fonts, spec);
  kernel::Region2 region;
  if (out.ok()) {
    for (std::string& w : out->warnings) scad::Warn(call, std::move(w));
    // OpenSCAD unions the glyphs, each by the non-zero rule, which differs from the even-odd
    // reading of the outlines as given where glyphs or a glyph's contours overlap. Without
    // the 2D booleans (or beyond their range) the outlines stay as given, and evaluation
    // reports what it cannot do with them.
    Result<kernel::Region2> united = UnionOfGlyphs(*out);
    region = united.ok() ? std::move(united).value() : std::move(out->region);
  } else if (out.error().code() == ErrorCode::kLimitExceeded) {
    Error e = std::move(out).error().At(call.loc);
    return scad::MakeFailing(call, "text", std::move(t), std::move(e));
  } else {
    // OpenSCAD draws nothing when it has no fonts.
    scad::Warn(call, out.error().message());
  }
  csg::ShapeLeaf leaf{std::make_shared<const kernel::Region2>(std::move(region)), "text"};
  return scad::MakeInstance(call, "text", std::move(t), csg::NodeKind(std::move(leaf)));
}

}  // namespace coons::io::text
