#pragma once
/// The JSON building blocks core/io shares (internal: not part of the installed runtime API): a
/// reader that records errors and warnings with JSON pointers, bounded parsing with positions,
/// canonical writing (load → save is byte-exact), and the species object in both directions.
/// Layout of the files: docs/seed-format.md.
#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/forest_io.h"
#include "io/load_result.h"
#include "species/species_params.h"

namespace seedwood::core {

/// JSON document type of core/io: keeps key order, so written files follow the table order.
using Json = nlohmann::ordered_json;

/// Reads typed values out of a parsed document, recording each problem as a LoadError of `file`
/// at the value's JSON pointer. Every read* returns false (and leaves `out` untouched) on error.
class JsonReader {
 public:
  /// A reader whose errors and warnings name `file`.
  explicit JsonReader(std::string file) : file_(std::move(file)) {}

  /// Records an error at `pointer`.
  void error(const std::string& pointer, std::string message);
  /// Records `e` as given: it may name another file (a species file referenced by a forest).
  void addError(LoadError e) { errors_.push_back(std::move(e)); }
  /// Records a warning at `pointer`.
  void warning(const std::string& pointer, std::string message);
  /// The member `key` of object `obj`, or nullptr when absent.
  [[nodiscard]] static const Json* find(const Json& obj, std::string_view key);
  /// True if `j` is an object, else records "expected an object, got …".
  bool expectObject(const Json& j, const std::string& pointer);
  /// True if `j` is an array, else records "expected an array, got …".
  bool expectArray(const Json& j, const std::string& pointer);
  /// Warns "unknown field, ignored" for each member of `obj` not in `known`, in document order.
  void warnUnknown(const Json& obj, const std::string& pointer, std::initializer_list<std::string_view> known);
  /// Same, with a vector of known keys.
  void warnUnknown(const Json& obj, const std::string& pointer, const std::vector<std::string_view>& known);
  /// A JSON number that fits a float (rounded to nearest).
  bool readFloat(const Json& j, const std::string& pointer, float& out);
  /// An array of exactly `n` numbers that fit floats.
  bool readFloats(const Json& j, const std::string& pointer, float* out, int n);
  /// A JSON true/false.
  bool readBool(const Json& j, const std::string& pointer, bool& out);
  /// A JSON string.
  bool readString(const Json& j, const std::string& pointer, std::string& out);
  /// An integer in [0, 2^32 - 1] (an integral float like 12.0 is accepted).
  bool readUint32(const Json& j, const std::string& pointer, uint32_t& out);
  /// One of `names` (JSON strings); `out` is its index.
  bool readEnum(const Json& j, const std::string& pointer, std::span<const std::string_view> names, int& out);
  /// Checks the "format" and "version" members of a file's top object; false if either is wrong.
  bool readHeader(const Json& top, std::string_view format, int version);

  /// Errors so far, in the order found.
  [[nodiscard]] const std::vector<LoadError>& errors() const { return errors_; }
  /// Warnings so far, in the order found.
  [[nodiscard]] const std::vector<LoadError>& warnings() const { return warnings_; }
  /// Moves the warnings out (for Expected::warnings).
  [[nodiscard]] std::vector<LoadError> takeWarnings() { return std::move(warnings_); }
  /// The file name errors are labelled with.
  [[nodiscard]] const std::string& file() const { return file_; }
  /// Repair mode (the editor opening a broken file): species values that fail validateSpecies are kept
  /// and listed in `*sink` instead of being errors. Null (the default): they are errors.
  void keepSpeciesProblems(std::vector<LoadError>* sink) { speciesProblems_ = sink; }
  [[nodiscard]] std::vector<LoadError>* speciesProblems() const { return speciesProblems_; }

 private:
  std::string file_;
  std::vector<LoadError>* speciesProblems_ = nullptr;
  std::vector<LoadError> errors_;
  std::vector<LoadError> warnings_;
};

/// `pointer` + "/" + `key`, with `key` escaped as RFC 6901 requires ("~" → "~0", "/" → "~1"); a key
/// that is not short printable ASCII is shown as quoteForMessage does (pointers are for messages).
[[nodiscard]] std::string jsonPointerChild(const std::string& pointer, std::string_view key);
/// `pointer` + "/" + `index`.
[[nodiscard]] std::string jsonPointerIndex(const std::string& pointer, std::size_t index);
/// Limits enforced while a document is parsed, before the value that would break one is built, so
/// parsing is linear in the text and memory is bounded by it: nesting depth (nlohmann's DOM copy
/// and destructor recurse), keys per object (nlohmann's ordered object finds keys linearly, so
/// 200,000 keys took 41 s) and values (an empty object costs ~100 bytes for 2 bytes of text).
/// Our formats need depth 7, at most 40 keys per object (docs/reliability.md).
struct JsonLimits {
  std::size_t maxDepth = 20;
  std::size_t maxObjectKeys = 256;
  std::size_t maxValues = 1u << 20;
};
/// Parses `text` as strict JSON within `limits`; duplicate keys are refused. A failure is one
/// error at "" giving line, column and byte. Never throws.
[[nodiscard]] Expected<Json> parseJsonText(std::string_view text, std::string_view fileName, const JsonLimits& limits = {});
/// `s` quoted for an error message: at most 40 code points ("…" after), control characters and
/// invalid UTF-8 escaped, so foreign text is never echoed raw.
[[nodiscard]] std::string quoteForMessage(std::string_view s);
/// `v` as a JSON number that prints as the shortest decimal reading back as `v` (integral values
/// print as integers: 4.0f → "4").
[[nodiscard]] Json jsonFromFloat(float v);
/// Canonical file text of `j`: 2-space indent, invalid UTF-8 replaced, trailing newline. Never throws.
[[nodiscard]] std::string dumpCanonicalJson(const Json& j);
/// The species object of `s` (with "format"/"version" first when `withHeader`). Pure.
[[nodiscard]] Json speciesToJson(const SpeciesParams& s, bool withHeader);
/// Reads the species object `j` at `pointer` into `out` (untouched on failure), validating it;
/// the header is required when `requireHeader`, else only checked if present. False on error.
/// A forest field at the top of a species object is an error ("a forest field in a document
/// labelled …"): a mislabelled forest must not validate as a default species.
bool readSpeciesJson(JsonReader& reader, const Json& j, const std::string& pointer, bool requireHeader,
                     SpeciesParams& out);
/// A species file's text, parsed and read (parseSpecies); `speciesProblems` non-null: repair mode
/// (JsonReader::keepSpeciesProblems). Never throws.
[[nodiscard]] Expected<SpeciesParams> readSpeciesText(std::string_view text, std::string_view fileName,
                                                      std::vector<LoadError>* speciesProblems);
/// The top-level keys of a species object ("format", "version", "levels", the groups and ungrouped fields).
[[nodiscard]] std::vector<std::string_view> speciesTopLevelKeys();
/// Reads a parsed forest document (parseForest after parsing; load_scene, which parses once).
/// A species field at its top is an error. Never throws but for allocation failures.
/// `speciesProblems` non-null: repair mode (JsonReader::keepSpeciesProblems), for the forest's species
/// too; forest numbers out of their ranges (forestValueProblems) are then kept and listed there as well.
[[nodiscard]] Expected<ForestDesc> readForestJson(const Json& top, const std::string& fileName, const SpeciesResolver& resolve,
                                                  std::vector<LoadError>* speciesProblems = nullptr);

}  // namespace seedwood::core
