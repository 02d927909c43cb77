// 3MF export through lib3mf: objects, base materials referenced from the triangles, units.
#include <Model/COM/NMR_DLLInterfaces.h>
#include <zip.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <unordered_map>
#include <vector>

#include "coons/io/atomic_file.h"
#include "coons/io/threemf.h"
#include "scene_parts.h"
#include "threemf_handle.h"

namespace coons::io {
namespace {

using detail::Lib3mfHandle;
using detail::Lib3mfObj;

Result<DWORD> UnitOf(const std::string& units) {
  static const std::map<std::string, DWORD> kUnits = {{"micron", NMR::MODELUNIT_MICROMETER},
                                                      {"micrometer", NMR::MODELUNIT_MICROMETER},
                                                      {"um", NMR::MODELUNIT_MICROMETER},
                                                      {"millimeter", NMR::MODELUNIT_MILLIMETER},
                                                      {"mm", NMR::MODELUNIT_MILLIMETER},
                                                      {"centimeter", NMR::MODELUNIT_CENTIMETER},
                                                      {"cm", NMR::MODELUNIT_CENTIMETER},
                                                      {"inch", NMR::MODELUNIT_INCH},
                                                      {"in", NMR::MODELUNIT_INCH},
                                                      {"foot", NMR::MODELUNIT_FOOT},
                                                      {"ft", NMR::MODELUNIT_FOOT},
                                                      {"meter", NMR::MODELUNIT_METER},
                                                      {"m", NMR::MODELUNIT_METER}};
  auto it = kUnits.find(units);
  if (it == kUnits.end())
    return MakeError(ErrorCode::kInvalidArgument,
                     "3MF export: unknown unit '" + units +
                         "' (expected micron, millimeter, centimeter, inch, foot or meter)");
  return it->second;
}

BYTE Byte(double v) { return static_cast<BYTE>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); }

// Calls a lib3mf function and turns a failure into a kIo error naming `what`.
#define COONS_3MF(instance, what, call)                                              \
  do {                                                                               \
    const LIB3MFRESULT rc_ = (call);                                                 \
    if (rc_ != 0)                                                                    \
      return MakeError(ErrorCode::kIo, std::string("3MF export: ") + (what) + ": " + \
                                           detail::Lib3mfMessage((instance), rc_));  \
  } while (0)

Status AddObject(Lib3mfObj model, const kernel::Mesh& mesh, const detail::PartObject& object,
                 DWORD groupId, const std::vector<DWORD>& materialSlot) {
  std::vector<NMR::MODELMESHVERTEX> vertices;
  std::vector<NMR::MODELMESHTRIANGLE> triangles;
  std::vector<DWORD> groups, slots;
  std::unordered_map<std::uint32_t, DWORD> local;
  for (std::size_t m = 0; m < object.trianglesByMaterial.size(); ++m) {
    for (std::uint32_t t : object.trianglesByMaterial[m]) {
      NMR::MODELMESHTRIANGLE tri;
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t v = mesh.triangles[t][k];
        auto [it, inserted] = local.emplace(v, static_cast<DWORD>(vertices.size()));
        if (inserted) {
          const kernel::Vec3& p = mesh.positions[v];
          vertices.push_back(
              {{static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)}});
        }
        tri.m_nIndices[k] = it->second;
      }
      triangles.push_back(tri);
      groups.push_back(groupId);
      slots.push_back(groupId ? materialSlot[m] : 0);
    }
  }
  if (vertices.size() > std::numeric_limits<DWORD>::max() - 1)
    return MakeError(ErrorCode::kLimitExceeded, "3MF export: more than 2^32-1 vertices");
  Lib3mfObj raw = nullptr;
  COONS_3MF(model, "adding an object", NMR::lib3mf_model_addmeshobject(model, &raw));
  Lib3mfHandle obj(raw);
  COONS_3MF(obj.get(), "naming an object",
            NMR::lib3mf_object_setnameutf8(obj.get(), object.name.c_str()));
  COONS_3MF(obj.get(), "setting the geometry of " + object.name,
            NMR::lib3mf_meshobject_setgeometry(
                obj.get(), vertices.data(), static_cast<DWORD>(vertices.size()), triangles.data(),
                static_cast<DWORD>(triangles.size())));
  if (groupId != 0) {
    Lib3mfObj handler = nullptr;
    COONS_3MF(obj.get(), "colouring " + object.name,
              NMR::lib3mf_meshobject_createpropertyhandler(obj.get(), &handler));
    Lib3mfHandle props(handler);
    COONS_3MF(
        props.get(), "colouring " + object.name,
        NMR::lib3mf_propertyhandler_setbasematerialarray(props.get(), groups.data(), slots.data()));
    // The object's own material too: some slicers read only the object-level property.
    Lib3mfObj defaults = nullptr;
    COONS_3MF(obj.get(), "colouring " + object.name,
              NMR::lib3mf_object_createdefaultpropertyhandler(obj.get(), &defaults));
    Lib3mfHandle def(defaults);
    COONS_3MF(def.get(), "colouring " + object.name,
              NMR::lib3mf_defaultpropertyhandler_setbasematerial(def.get(), groupId, slots[0]));
  }
  Lib3mfObj item = nullptr;
  COONS_3MF(model, "adding a build item",
            NMR::lib3mf_model_addbuilditem(model, obj.get(), nullptr, &item));
  Lib3mfHandle itemHandle(item);
  return {};
}

// lib3mf 1.8 writes every entry as ZIP64 with local headers that do not match the central
// directory ("extra -8 bytes preceding this file", says zipinfo); assimp's unzip then cannot
// read the package. The entries are copied into a plain ZIP archive written by libzip.
Result<std::string> Rezip(const std::string& package) {
  auto fail = [](const std::string& what) {
    return MakeError(ErrorCode::kIo, "3MF export: re-zipping the package: " + what);
  };
  zip_error_t error;
  zip_error_init(&error);
  zip_source_t* inSource = zip_source_buffer_create(package.data(), package.size(), 0, &error);
  if (!inSource) return fail(zip_error_strerror(&error));
  zip_t* in = zip_open_from_source(inSource, ZIP_RDONLY, &error);
  if (!in) {
    zip_source_free(inSource);
    return fail(zip_error_strerror(&error));
  }
  std::unique_ptr<zip_t, void (*)(zip_t*)> inHandle(in, zip_discard);
  std::vector<std::pair<std::string, std::string>> entries;
  const zip_int64_t count = zip_get_num_entries(in, 0);
  for (zip_int64_t i = 0; i < count; ++i) {
    zip_stat_t st;
    if (zip_stat_index(in, i, 0, &st) != 0 || !(st.valid & ZIP_STAT_SIZE) || !st.name)
      return fail(zip_strerror(in));
    std::string data(st.size, '\0');
    zip_file_t* f = zip_fopen_index(in, i, 0);
    if (!f) return fail(zip_strerror(in));
    const zip_int64_t got = zip_fread(f, data.data(), st.size);
    zip_fclose(f);
    if (got < 0 || static_cast<zip_uint64_t>(got) != st.size) return fail("short read");
    entries.emplace_back(st.name, std::move(data));
  }
  zip_source_t* outSource = zip_source_buffer_create(nullptr, 0, 0, &error);
  if (!outSource) return fail(zip_error_strerror(&error));
  zip_source_keep(outSource);  // read back after zip_close
  std::unique_ptr<zip_source_t, void (*)(zip_source_t*)> outHandle(outSource, zip_source_free);
  zip_t* out = zip_open_from_source(outSource, ZIP_TRUNCATE, &error);
  if (!out) return fail(zip_error_strerror(&error));
  for (const auto& [name, data] : entries) {
    zip_source_t* s = zip_source_buffer(out, data.data(), data.size(), 0);
    const zip_int64_t index = s ? zip_file_add(out, name.c_str(), s, ZIP_FL_ENC_UTF_8) : -1;
    if (index < 0) {
      if (s) zip_source_free(s);
      const std::string why = zip_strerror(out);
      zip_discard(out);
      return fail(why);
    }
    // Deflate level 6: libzip's default 9 takes three times as long for 8% less (1M
    // triangles: 7.4 MB in 6.8 s against 6.8 MB in 19 s).
    zip_set_file_compression(out, static_cast<zip_uint64_t>(index), ZIP_CM_DEFLATE, 6);
    // A fixed time (2000-01-01) keeps the package the same from run to run.
    zip_file_set_mtime(out, static_cast<zip_uint64_t>(index), 946728000, 0);
  }
  if (zip_close(out) != 0) {
    const std::string why = zip_strerror(out);
    zip_discard(out);
    return fail(why);
  }
  if (zip_source_open(outSource) != 0 || zip_source_seek(outSource, 0, SEEK_END) != 0)
    return fail("cannot read the new archive back");
  const zip_int64_t size = zip_source_tell(outSource);
  std::string bytes(size > 0 ? static_cast<std::size_t>(size) : 0, '\0');
  const bool ok = size >= 0 && zip_source_seek(outSource, 0, SEEK_SET) == 0 &&
                  zip_source_read(outSource, bytes.data(), bytes.size()) == size;
  zip_source_close(outSource);
  if (!ok) return fail("cannot read the new archive back");
  return bytes;
}

// Where lib3mf writes the package: a growing buffer with a write position (the ZIP writer
// seeks back to patch headers).
struct Sink {
  std::string data;
  std::size_t position = 0;
  static std::uint32_t Write(const BYTE* bytes, std::uint32_t size, void* user) {
    Sink& s = *static_cast<Sink*>(user);
    if (s.position + size > s.data.size()) s.data.resize(s.position + size);
    std::memcpy(s.data.data() + s.position, bytes, size);
    s.position += size;
    return 0;
  }
  static std::uint32_t Seek(std::uint64_t position, void* user) {
    Sink& s = *static_cast<Sink*>(user);
    if (position > s.data.size()) return 1;
    s.position = static_cast<std::size_t>(position);
    return 0;
  }
};

Result<std::string> Package(const kernel::Mesh& mesh, const ThreeMfOptions& options) {
  COONS_ASSIGN_OR_RETURN(DWORD unit, UnitOf(options.units));
  if (!mesh.IndicesValid())
    return MakeError(ErrorCode::kInvalidArgument, "3MF export: mesh has invalid indices");
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const kernel::Vec3& p = mesh.positions[i];
    for (double c : {p.x, p.y, p.z})
      if (!(std::abs(c) <= std::numeric_limits<float>::max()))
        return MakeError(ErrorCode::kInvalidArgument,
                         "3MF export: vertex " + std::to_string(i) +
                             " is not finite in float32 (3MF's precision)");
  }
  const detail::SceneParts parts = detail::SplitScene(mesh, options.scene);
  Lib3mfObj raw = nullptr;
  COONS_3MF(nullptr, "creating a model", NMR::lib3mf_createmodel(&raw));
  Lib3mfHandle model(raw);
  COONS_3MF(model.get(), "setting the unit", NMR::lib3mf_model_setunit(model.get(), unit));
  DWORD groupId = 0;
  std::vector<DWORD> slots;
  if (parts.anyColor) {
    Lib3mfObj group = nullptr;
    COONS_3MF(model.get(), "adding materials",
              NMR::lib3mf_model_addbasematerialgroup(model.get(), &group));
    Lib3mfHandle groupHandle(group);
    COONS_3MF(group, "adding materials", NMR::lib3mf_resource_getresourceid(group, &groupId));
    for (const detail::PartMaterial& m : parts.materials) {
      DWORD slot = 0;
      COONS_3MF(group, "adding material " + m.name,
                NMR::lib3mf_basematerial_addmaterialutf8(group, m.name.c_str(), Byte(m.srgba.r),
                                                         Byte(m.srgba.g), Byte(m.srgba.b), &slot));
      COONS_3MF(
          group, "colouring material " + m.name,
          NMR::lib3mf_basematerial_setdisplaycolorrgba(
              group, slot, Byte(m.srgba.r), Byte(m.srgba.g), Byte(m.srgba.b), Byte(m.srgba.a)));
      slots.push_back(slot);
    }
  }
  for (const detail::PartObject& object : parts.objects)
    COONS_RETURN_IF_ERROR(AddObject(model.get(), mesh, object, groupId, slots));
  Lib3mfObj writerRaw = nullptr;
  COONS_3MF(model.get(), "creating the writer",
            NMR::lib3mf_model_querywriter(model.get(), "3mf", &writerRaw));
  Lib3mfHandle writer(writerRaw);
  // One pass into memory (lib3mf's getstreamsize would write the whole package once more
  // to measure it). lib3mf 1.x's callbacks return 0 for success.
  Sink sink;
  COONS_3MF(writer.get(), "writing the package",
            NMR::lib3mf_writer_writetocallback(writer.get(), reinterpret_cast<void*>(&Sink::Write),
                                               reinterpret_cast<void*>(&Sink::Seek), &sink));
  const std::string& bytes = sink.data;
  return Rezip(bytes);
}

}  // namespace

Status WriteThreeMf(const std::string& path, const kernel::Mesh& mesh,
                    const ThreeMfOptions& options) {
  COONS_ASSIGN_OR_RETURN(std::string bytes, Package(mesh, options));
  return WriteFileAtomically(path, [&](std::ostream& out) -> Status {
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return {};
  });
}

}  // namespace coons::io
