// 3MF import through lib3mf: build items, components, base materials and colours.
#include <Model/COM/NMR_DLLInterfaces.h>

#include <map>
#include <tuple>
#include <vector>

#include "coons/io/atomic_file.h"
#include "coons/io/threemf.h"
#include "coons/kernel/transform.h"
#include "point_weld.h"
#include "threemf_handle.h"

namespace coons::io {
namespace {

using detail::Lib3mfHandle;
using detail::Lib3mfObj;

constexpr int kMaxComponentDepth = 32;

#define COONS_3MF_READ(instance, what, call)                                               \
  do {                                                                                     \
    const LIB3MFRESULT rc_ = (call);                                                       \
    if (rc_ != 0)                                                                          \
      return MakeError(ErrorCode::kParse,                                                  \
                       std::string(what) + ": " + detail::Lib3mfMessage((instance), rc_)); \
  } while (0)

kernel::Transform FromLib3mf(const NMR::MODELTRANSFORM& t) {
  kernel::Mat4 m(1.0);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) m[c][r] = t.m_fFields[r][c];
  return kernel::Transform(m);
}

class Collector {
 public:
  Collector(Lib3mfObj model, const MeshReadOptions& options) : model_(model), options_(options) {}

  Status AddObject(Lib3mfObj object, const kernel::Transform& xf, int depth) {
    DWORD id = 0;
    COONS_3MF_READ(object, "reading an object", NMR::lib3mf_resource_getresourceid(object, &id));
    const std::string where = "object " + std::to_string(id);
    if (depth > kMaxComponentDepth)
      return MakeError(ErrorCode::kParse, where + ": components nested deeper than " +
                                              std::to_string(kMaxComponentDepth) + " levels");
    BOOL isMesh = false, isComponents = false;
    COONS_3MF_READ(object, where, NMR::lib3mf_object_ismeshobject(object, &isMesh));
    COONS_3MF_READ(object, where, NMR::lib3mf_object_iscomponentsobject(object, &isComponents));
    if (isMesh) return AddMesh(object, xf, where);
    if (!isComponents) return {};
    DWORD count = 0;
    COONS_3MF_READ(object, where, NMR::lib3mf_componentsobject_getcomponentcount(object, &count));
    for (DWORD c = 0; c < count; ++c) {
      Lib3mfObj comp = nullptr;
      COONS_3MF_READ(object, where, NMR::lib3mf_componentsobject_getcomponent(object, c, &comp));
      Lib3mfHandle component(comp);
      NMR::MODELTRANSFORM t;
      COONS_3MF_READ(comp, where, NMR::lib3mf_component_gettransform(comp, &t));
      Lib3mfObj child = nullptr;
      COONS_3MF_READ(comp, where, NMR::lib3mf_component_getobjectresource(comp, &child));
      Lib3mfHandle childHandle(child);
      COONS_RETURN_IF_ERROR(AddObject(child, xf * FromLib3mf(t), depth + 1));
    }
    return {};
  }

  ImportedMesh Finish() { return std::move(out_); }

 private:
  Status AddMesh(Lib3mfObj object, const kernel::Transform& xf, const std::string& where) {
    DWORD vertexCount = 0, triangleCount = 0;
    COONS_3MF_READ(object, where, NMR::lib3mf_meshobject_getvertexcount(object, &vertexCount));
    COONS_3MF_READ(object, where, NMR::lib3mf_meshobject_gettrianglecount(object, &triangleCount));
    if (options_.maxTriangles > 0 &&
        out_.mesh.triangles.size() + triangleCount > options_.maxTriangles)
      return MakeError(
          ErrorCode::kLimitExceeded,
          where + ": more than " + std::to_string(options_.maxTriangles) + " triangles");
    if (triangleCount == 0) return {};
    std::vector<NMR::MODELMESHVERTEX> vertices(vertexCount);
    std::vector<NMR::MODELMESHTRIANGLE> triangles(triangleCount);
    DWORD got = 0;
    COONS_3MF_READ(object, where,
                   NMR::lib3mf_meshobject_getvertices(object, vertices.data(), vertexCount, &got));
    COONS_3MF_READ(
        object, where,
        NMR::lib3mf_meshobject_gettriangleindices(object, triangles.data(), triangleCount, &got));
    std::vector<std::uint32_t> sources(triangleCount);
    COONS_RETURN_IF_ERROR(Sources(object, where, sources));
    std::vector<std::uint32_t> welded(vertexCount);
    for (DWORD v = 0; v < vertexCount; ++v) {
      const float* f = vertices[v].m_fPosition;
      welded[v] = weld_.Add(xf.ApplyPoint({f[0], f[1], f[2]}), out_.mesh.positions);
    }
    const bool flip = glm::determinant(kernel::Mat3(xf.matrix())) < 0.0;
    for (DWORD t = 0; t < triangleCount; ++t) {
      kernel::Triangle tri;
      for (int k = 0; k < 3; ++k) {
        const DWORD i = triangles[t].m_nIndices[k];
        if (i >= vertexCount)
          return MakeError(ErrorCode::kParse, where + ": triangle " + std::to_string(t) +
                                                  " has vertex index " + std::to_string(i) +
                                                  " past its " + std::to_string(vertexCount) +
                                                  " vertices");
        tri[k] = welded[i];
      }
      if (flip) std::swap(tri[1], tri[2]);
      out_.mesh.triangles.push_back(tri);
      out_.mesh.sourceIds.push_back(sources[t]);
    }
    return {};
  }

  // The source id of each triangle from its property: a base material or a colour.
  Status Sources(Lib3mfObj object, const std::string& where, std::vector<std::uint32_t>& sources) {
    Lib3mfObj raw = nullptr;
    COONS_3MF_READ(object, where, NMR::lib3mf_meshobject_createpropertyhandler(object, &raw));
    Lib3mfHandle props(raw);
    for (std::size_t t = 0; t < sources.size(); ++t) {
      NMR::eModelPropertyType type = NMR::MODELPROPERTYTYPE_NONE;
      COONS_3MF_READ(
          raw, where,
          NMR::lib3mf_propertyhandler_getpropertytype(raw, static_cast<DWORD>(t), &type));
      Key key{0, 0, 0};
      std::optional<kernel::Vec4> color;
      if (type == NMR::MODELPROPERTYTYPE_BASEMATERIALS) {
        DWORD group = 0, index = 0;
        COONS_3MF_READ(raw, where,
                       NMR::lib3mf_propertyhandler_getbasematerial(raw, static_cast<DWORD>(t),
                                                                   &group, &index));
        key = {1, group, index};
        if (!sources_.count(key)) {
          COONS_ASSIGN_OR_RETURN(color, MaterialColor(group, index, where));
        }
      } else if (type == NMR::MODELPROPERTYTYPE_COLOR) {
        NMR::MODELMESH_TRIANGLECOLOR_SRGB c;
        COONS_3MF_READ(raw, where,
                       NMR::lib3mf_propertyhandler_getcolor(raw, static_cast<DWORD>(t), &c));
        const auto& s = c.m_Colors[0];
        key = {
            2,
            (DWORD(s.m_Red) << 24) | (DWORD(s.m_Green) << 16) | (DWORD(s.m_Blue) << 8) | s.m_Alpha,
            0};
        color =
            kernel::Vec4{s.m_Red / 255.0, s.m_Green / 255.0, s.m_Blue / 255.0, s.m_Alpha / 255.0};
      }
      auto [it, inserted] =
          sources_.emplace(key, static_cast<std::uint32_t>(out_.sourceColors.size()));
      if (inserted) out_.sourceColors.push_back(color);
      sources[t] = it->second;
    }
    return {};
  }

  Result<std::optional<kernel::Vec4>> MaterialColor(DWORD group, DWORD index,
                                                    const std::string& where) {
    Lib3mfObj raw = nullptr;
    COONS_3MF_READ(model_, where + ": base material group " + std::to_string(group),
                   NMR::lib3mf_model_getbasematerialbyid(model_, group, &raw));
    Lib3mfHandle material(raw);
    BYTE r = 0, g = 0, b = 0, a = 0;
    COONS_3MF_READ(raw, where + ": base material " + std::to_string(index),
                   NMR::lib3mf_basematerial_getdisplaycolor(raw, index, &r, &g, &b, &a));
    return std::optional<kernel::Vec4>(kernel::Vec4{r / 255.0, g / 255.0, b / 255.0, a / 255.0});
  }

  using Key = std::tuple<int, DWORD, DWORD>;
  Lib3mfObj model_;
  const MeshReadOptions& options_;
  ImportedMesh out_;
  detail::PointWelder weld_;
  std::map<Key, std::uint32_t> sources_;
};

Result<ImportedMesh> ParseImpl(const std::string& bytes, const MeshReadOptions& options) {
  Lib3mfObj raw = nullptr;
  COONS_3MF_READ(nullptr, "creating a model", NMR::lib3mf_createmodel(&raw));
  Lib3mfHandle model(raw);
  Lib3mfObj readerRaw = nullptr;
  COONS_3MF_READ(model.get(), "creating the reader",
                 NMR::lib3mf_model_queryreader(model.get(), "3mf", &readerRaw));
  Lib3mfHandle reader(readerRaw);
  // lib3mf takes a non-const buffer but only reads it.
  std::string copy = bytes;
  COONS_3MF_READ(reader.get(), "not a readable 3MF package",
                 NMR::lib3mf_reader_readfrombuffer(
                     reader.get(), reinterpret_cast<BYTE*>(copy.data()), copy.size()));
  Collector collector(model.get(), options);
  Lib3mfObj itemsRaw = nullptr;
  COONS_3MF_READ(model.get(), "reading the build items",
                 NMR::lib3mf_model_getbuilditems(model.get(), &itemsRaw));
  Lib3mfHandle items(itemsRaw);
  for (int n = 0;; ++n) {
    BOOL more = false;
    COONS_3MF_READ(itemsRaw, "reading the build items",
                   NMR::lib3mf_builditemiterator_movenext(itemsRaw, &more));
    if (!more) break;
    Lib3mfObj itemRaw = nullptr;
    const std::string where = "build item " + std::to_string(n);
    COONS_3MF_READ(itemsRaw, where, NMR::lib3mf_builditemiterator_getcurrent(itemsRaw, &itemRaw));
    Lib3mfHandle item(itemRaw);
    NMR::MODELTRANSFORM t;
    COONS_3MF_READ(itemRaw, where, NMR::lib3mf_builditem_getobjecttransform(itemRaw, &t));
    Lib3mfObj objectRaw = nullptr;
    COONS_3MF_READ(itemRaw, where, NMR::lib3mf_builditem_getobjectresource(itemRaw, &objectRaw));
    Lib3mfHandle object(objectRaw);
    COONS_RETURN_IF_ERROR(collector.AddObject(objectRaw, FromLib3mf(t), 0));
  }
  return collector.Finish();
}

}  // namespace

Result<ImportedMesh> ParseThreeMf(const std::string& bytes, const std::string& nameForErrors,
                                  const MeshReadOptions& options) {
  Result<ImportedMesh> r = ParseImpl(bytes, options);
  if (r.ok()) return r;
  return Error(r.error().code(), nameForErrors + ": " + r.error().message());
}

Result<ImportedMesh> ReadThreeMf(const std::string& path, const MeshReadOptions& options) {
  COONS_ASSIGN_OR_RETURN(std::string bytes, ReadFile(path));
  return ParseThreeMf(bytes, path, options);
}

}  // namespace coons::io
