#include "app/script/document_json.h"

#include <type_traits>

#include "io/forest_io.h"
#include "species/param_table.h"

namespace seedwood::editor {
namespace {

template <class T>
void readByType(core::JsonReader& reader, const core::Json& j, const std::string& pointer, T& out) {
  if constexpr (std::is_same_v<T, float>) {
    (void)reader.readFloat(j, pointer, out);
  } else if constexpr (std::is_same_v<T, core::Color>) {
    float c[3];
    if (reader.readFloats(j, pointer, c, 3)) out = core::Color{c[0], c[1], c[2]};
  } else if constexpr (std::is_same_v<T, bool>) {
    (void)reader.readBool(j, pointer, out);
  } else {
    static_assert(std::is_same_v<T, std::string>);
    (void)reader.readString(j, pointer, out);
  }
}

}  // namespace

bool readSpeciesByType(core::JsonReader& reader, const core::Json& j, const std::string& pointer,
                       core::SpeciesParams& out) {
  const size_t before = reader.errors().size();
  if (!reader.expectObject(j, pointer)) return false;
  core::SpeciesParams s;
  core::visitSpeciesFields(s, [&](auto& field, const core::FieldInfo& info) {
    const core::Json* holder = &j;
    std::string p = pointer;
    if (!info.group.empty()) {
      holder = core::JsonReader::find(j, info.group);
      p = core::jsonPointerChild(pointer, info.group);
      if (holder == nullptr || !holder->is_object()) return;
    }
    if (const core::Json* v = core::JsonReader::find(*holder, info.key)) {
      readByType(reader, *v, core::jsonPointerChild(p, info.key), field);
    }
  });
  if (const core::Json* levels = core::JsonReader::find(j, "levels")) {
    const std::string p = core::jsonPointerChild(pointer, "levels");
    if (reader.expectArray(*levels, p)) {
      if (levels->size() > static_cast<size_t>(core::kMaxLevels)) {
        reader.error(p, "must have 0 to " + std::to_string(core::kMaxLevels) + " entries, got " +
                            std::to_string(levels->size()));
      } else {
        s.levels = static_cast<int>(levels->size());
        for (size_t i = 0; i < levels->size(); ++i) {
          const core::Json& level = (*levels)[i];
          const std::string lp = core::jsonPointerIndex(p, i);
          if (!reader.expectObject(level, lp)) continue;
          core::visitLevelFields(s.level[i], [&](auto& field, const core::FieldInfo& info) {
            if (const core::Json* v = core::JsonReader::find(level, info.key)) {
              readByType(reader, *v, core::jsonPointerChild(lp, info.key), field);
            }
          });
        }
      }
    }
  }
  if (const core::Json* seeds = core::JsonReader::find(j, core::kCuratedSeedsInfo.key); seeds && seeds->is_array()) {
    const std::string p = core::jsonPointerChild(pointer, core::kCuratedSeedsInfo.key);
    for (size_t i = 0; i < seeds->size() && i < core::kMaxCuratedSeeds; ++i) {  // kept, not lost by a script or a recovery
      uint32_t seed = 0;
      if (reader.readUint32((*seeds)[i], core::jsonPointerIndex(p, i), seed)) s.curatedSeeds.push_back(seed);
    }
  }
  if (reader.errors().size() != before) return false;
  out = std::move(s);
  return true;
}

core::Json documentJson(const core::ForestDesc& f) {
  core::ForestDesc embedded = f;
  for (core::SpeciesEntry& s : embedded.species) s.path.clear();
  for (core::TreeInstance& t : embedded.trees) {
    if (t.species >= embedded.species.size()) t.species = 0;  // writeForest's precondition (mid-edit documents)
  }
  if (embedded.species.empty()) embedded.trees.clear();
  core::Expected<core::Json> j = core::parseJsonText(core::writeForest(embedded), "document");
  if (!j) return core::Json::object();
  core::Json out = std::move(j).value();
  // The physical response is written only when it differs from the defaults: scripts see (and set) it always.
  for (size_t i = 0; i < embedded.species.size() && out.contains("species") && i < out["species"].size(); ++i) {
    core::visitSpeciesFields(embedded.species[i].params, [&](const auto& field, const core::FieldInfo& info) {
      if constexpr (std::is_same_v<std::remove_cvref_t<decltype(field)>, float>) {
        if (info.group == core::kPhysicsGroup) out["species"][i]["params"][std::string(info.group)][std::string(info.key)] = field;
      }
    });
  }
  return out;
}

bool applyDocumentJson(const core::Json& j, core::ForestDesc& doc, std::string* error) {
  core::JsonReader reader("document");
  if (!reader.expectObject(j, "")) {
    if (error) *error = "the document must be an object";
    return false;
  }
  // Species by type first; then the forest with valid stand-in species, so only the forest's own fields
  // are range-checked by its reader.
  std::vector<core::SpeciesParams> params;
  core::Json forest = j;
  if (const core::Json* species = core::JsonReader::find(j, "species"); species && species->is_array()) {
    for (size_t i = 0; i < species->size(); ++i) {
      const core::Json& entry = (*species)[i];
      const std::string p = core::jsonPointerIndex("/species", i);
      core::SpeciesParams sp;
      const core::Json* embedded = entry.is_object() ? core::JsonReader::find(entry, "params") : nullptr;
      if (embedded == nullptr) {
        reader.error(p, "expected {\"id\", \"params\"}");
      } else if (readSpeciesByType(reader, *embedded, core::jsonPointerChild(p, "params"), sp)) {
        forest["species"][i]["params"] = core::Json::object();
      }
      params.push_back(sp);
    }
  }
  if (reader.errors().empty()) {
    core::Expected<core::ForestDesc> parsed = core::parseForest(core::dumpCanonicalJson(forest), "document", "");
    if (!parsed) {
      for (const core::LoadError& e : parsed.errors()) reader.error(e.pointer, e.message);
    } else {
      core::ForestDesc out = std::move(parsed).value();
      for (size_t i = 0; i < out.species.size() && i < params.size(); ++i) {
        out.species[i].params = params[i];
        if (i < doc.species.size()) out.species[i].path = doc.species[i].path;
      }
      out.camera.nearPlane = doc.camera.nearPlane;  // not part of the file
      out.camera.farPlane = doc.camera.farPlane;
      doc = std::move(out);
      return true;
    }
  }
  if (error) {
    error->clear();
    for (const core::LoadError& e : reader.errors()) *error += (error->empty() ? "" : "; ") + e.pointer + ": " + e.message;
  }
  return false;
}

}  // namespace seedwood::editor
