#include "io/json_reader.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <charconv>
#include <cmath>
#include <exception>
#include <iterator>
#include <limits>
#include <type_traits>

#include "io/species_io.h"
#include "species/param_table.h"
#include "species/validate_species.h"

namespace seedwood::core {

// ---------------------------------------------------------------------------------------------
// JSON building blocks

std::string jsonPointerChild(const std::string& pointer, std::string_view key) {
  // Our own keys are short ASCII words: anything else is foreign and is shown escaped and cut.
  const bool plain = key.size() <= 40 && std::all_of(key.begin(), key.end(), [](char c) {
                       return static_cast<unsigned char>(c) >= 0x20 && static_cast<unsigned char>(c) < 0x7F &&
                              c != '"' && c != '\\';
                     });
  std::string shown;
  if (!plain) {
    shown = quoteForMessage(key);
    key = std::string_view(shown).substr(1, shown.size() - 2);  // without the quotes
  }
  std::string out = pointer + "/";
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

std::string jsonPointerIndex(const std::string& pointer, std::size_t index) {
  return pointer + "/" + std::to_string(index);
}

void JsonReader::error(const std::string& pointer, std::string message) {
  errors_.push_back({file_, pointer, std::move(message)});
}

void JsonReader::warning(const std::string& pointer, std::string message) {
  warnings_.push_back({file_, pointer, std::move(message)});
}

const Json* JsonReader::find(const Json& obj, std::string_view key) {
  if (!obj.is_object()) return nullptr;
  const auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

bool JsonReader::expectObject(const Json& j, const std::string& pointer) {
  if (j.is_object()) return true;
  error(pointer, std::string("expected an object, got ") + j.type_name());
  return false;
}

bool JsonReader::expectArray(const Json& j, const std::string& pointer) {
  if (j.is_array()) return true;
  error(pointer, std::string("expected an array, got ") + j.type_name());
  return false;
}

void JsonReader::warnUnknown(const Json& obj, const std::string& pointer, std::initializer_list<std::string_view> known) {
  warnUnknown(obj, pointer, std::vector<std::string_view>(known));
}

void JsonReader::warnUnknown(const Json& obj, const std::string& pointer, const std::vector<std::string_view>& known) {
  if (!obj.is_object()) return;
  for (const auto& item : obj.items()) {
    if (std::find(known.begin(), known.end(), std::string_view(item.key())) == known.end()) {
      warning(jsonPointerChild(pointer, item.key()), "unknown field, ignored");
    }
  }
}

bool JsonReader::readFloat(const Json& j, const std::string& pointer, float& out) {
  if (!j.is_number()) {
    error(pointer, std::string("expected a number, got ") + j.type_name());
    return false;
  }
  const double d = j.get<double>();
  if (!(std::fabs(d) <= static_cast<double>(std::numeric_limits<float>::max()))) {
    error(pointer, "number does not fit a 32-bit float, got " + formatDouble(d));
    return false;
  }
  out = static_cast<float>(d);
  return true;
}

bool JsonReader::readFloats(const Json& j, const std::string& pointer, float* out, int n) {
  if (!j.is_array() || j.size() != static_cast<std::size_t>(n)) {
    error(pointer, "expected an array of " + std::to_string(n) + " numbers, got " +
                       (j.is_array() ? std::to_string(j.size()) + " elements" : std::string(j.type_name())));
    return false;
  }
  assert(n <= 4);
  float values[4] = {};
  bool ok = true;
  for (int i = 0; i < n; ++i) ok = readFloat(j[static_cast<std::size_t>(i)], jsonPointerIndex(pointer, static_cast<std::size_t>(i)), values[i]) && ok;
  if (ok) std::copy(values, values + n, out);
  return ok;
}

bool JsonReader::readBool(const Json& j, const std::string& pointer, bool& out) {
  if (!j.is_boolean()) {
    error(pointer, std::string("expected true or false, got ") + j.type_name());
    return false;
  }
  out = j.get<bool>();
  return true;
}

bool JsonReader::readString(const Json& j, const std::string& pointer, std::string& out) {
  if (!j.is_string()) {
    error(pointer, std::string("expected a string, got ") + j.type_name());
    return false;
  }
  out = j.get<std::string>();
  return true;
}

bool JsonReader::readUint32(const Json& j, const std::string& pointer, uint32_t& out) {
  constexpr uint64_t kMax = std::numeric_limits<uint32_t>::max();
  if (!j.is_number()) {
    error(pointer, std::string("expected an integer, got ") + j.type_name());
    return false;
  }
  bool fits = false;
  if (j.is_number_unsigned()) {
    fits = j.get<uint64_t>() <= kMax;
  } else if (j.is_number_float()) {
    const double d = j.get<double>();
    fits = d >= 0 && d <= static_cast<double>(kMax) && std::floor(d) == d;
  }
  if (!fits) {  // negative integers land here too
    error(pointer, "must be an integer in [0, " + std::to_string(kMax) + "], got " + j.dump());
    return false;
  }
  out = j.is_number_unsigned() ? static_cast<uint32_t>(j.get<uint64_t>()) : static_cast<uint32_t>(j.get<double>());
  return true;
}

namespace {

std::string quotedList(std::span<const std::string_view> names) {
  std::string out;
  for (std::string_view n : names) out += (out.empty() ? "\"" : ", \"") + std::string(n) + "\"";
  return out;
}

}  // namespace

bool JsonReader::readEnum(const Json& j, const std::string& pointer, std::span<const std::string_view> names,
                          int& out) {
  const std::string expected = "expected one of " + quotedList(names) + ", got ";
  if (!j.is_string()) {
    error(pointer, expected + j.type_name());
    return false;
  }
  const auto& s = j.get_ref<const std::string&>();
  const auto it = std::find(names.begin(), names.end(), std::string_view(s));
  if (it == names.end()) {
    error(pointer, expected + quoteForMessage(s));
    return false;
  }
  out = static_cast<int>(it - names.begin());
  return true;
}

bool JsonReader::readHeader(const Json& top, std::string_view format, int version) {
  const std::size_t before = errors_.size();
  const std::string wantFormat = "expected \"" + std::string(format) + "\", got ";
  if (const Json* f = find(top, "format"); !f) {
    error("/format", "missing, expected \"" + std::string(format) + "\"");
  } else if (!f->is_string()) {
    error("/format", wantFormat + f->type_name());
  } else if (const std::string& got = f->get_ref<const std::string&>(); got != format) {
    // Only our own format names are quoted back; anything else is foreign text.
    const bool ours = got == kSpeciesFormat || got == "seedwood.forest" || got == "seedwood.pack";
    error("/format", wantFormat + (ours ? quoteForMessage(got) : std::string("a format this build does not know")));
  }
  const std::string wantVersion = "expected the integer " + std::to_string(version) + ", got ";
  if (const Json* v = find(top, "version"); !v) {
    error("/version", "missing, expected " + std::to_string(version));
  } else if (!v->is_number_integer()) {  // also true for unsigned
    error("/version", wantVersion + (v->is_number() ? v->dump() : std::string(v->type_name())));
  } else if (!v->is_number_unsigned() || v->get<uint64_t>() != static_cast<uint64_t>(version)) {
    error("/version", "unsupported version " + v->dump() + " (this build reads version " +
                          std::to_string(version) + ")");
  }
  return errors_.size() == before;
}

namespace {

/// nlohmann's message without "[json.exception.x.n] " and "parse error at line l, column c: ".
std::string reasonOf(const std::string& what) {
  std::string s = what;
  if (const std::size_t bracket = s.find("] "); s.rfind("[json.exception.", 0) == 0 && bracket != std::string::npos) {
    s.erase(0, bracket + 2);
  }
  if (s.rfind("parse error", 0) == 0) {
    if (const std::size_t colon = s.find(": "); colon != std::string::npos) s.erase(0, colon + 2);
  }
  // "…; last read: '<the file's text>'" would echo foreign content: the position says where.
  if (const std::size_t last = s.find("; last read:"); last != std::string::npos) s.erase(last);
  return s;
}

LoadError parseFailure(std::string_view text, std::string_view fileName, std::size_t byte, std::string_view what,
                       const std::string& reason) {
  // nlohmann's byte is the 1-based index of the last character read.
  const std::size_t before = std::min(byte > 0 ? byte - 1 : 0, text.size());
  const std::string_view prefix = text.substr(0, before);
  const std::size_t line = 1 + static_cast<std::size_t>(std::count(prefix.begin(), prefix.end(), '\n'));
  const std::size_t lastNewline = prefix.rfind('\n');
  const std::size_t column = lastNewline == std::string_view::npos ? before + 1 : before - lastNewline;
  return LoadError{std::string(fileName), "",
                   std::string(what) + " at line " + std::to_string(line) + ", column " + std::to_string(column) + " (byte " +
                       std::to_string(byte) + "): " + reason};
}

}  // namespace

namespace {

/// A character iterator that tells, through `seen`, how far the parser has read: the byte offset of
/// a limit violation, which SAX callbacks are not given.
struct CountingIterator {
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;
  const char* p = nullptr;
  const char** seen = nullptr;
  reference operator*() const { return *p; }
  CountingIterator& operator++() {
    *seen = ++p;
    return *this;
  }
  CountingIterator operator++(int) {
    CountingIterator old = *this;
    ++*this;
    return old;
  }
  bool operator==(const CountingIterator& o) const { return p == o.p; }
  bool operator!=(const CountingIterator& o) const { return p != o.p; }
};

/// nlohmann's DOM builder behind the limits of JsonLimits: every event is checked before it is
/// forwarded, so a document over a limit is refused before the value that breaks it is allocated.
/// Duplicate keys are refused too (nlohmann would keep the last one silently).
class LimitedDomBuilder {
 public:
  using number_integer_t = Json::number_integer_t;
  using number_unsigned_t = Json::number_unsigned_t;
  using number_float_t = Json::number_float_t;
  using string_t = Json::string_t;
  using binary_t = Json::binary_t;

  LimitedDomBuilder(Json& root, const JsonLimits& limits) : dom_(root, /*allow_exceptions=*/false), limits_(limits) {}

  bool null() { return value() && dom_.null(); }
  bool boolean(bool v) { return value() && dom_.boolean(v); }
  bool number_integer(number_integer_t v) { return value() && dom_.number_integer(v); }
  bool number_unsigned(number_unsigned_t v) { return value() && dom_.number_unsigned(v); }
  bool number_float(number_float_t v, const string_t& s) { return value() && dom_.number_float(v, s); }
  bool string(string_t& v) { return value() && dom_.string(v); }
  bool binary(binary_t& v) { return value() && dom_.binary(v); }
  bool start_object(std::size_t n) {
    if (!value() || !open()) return false;
    keys_.emplace_back();
    return dom_.start_object(n);
  }
  bool key(string_t& k) {
    std::vector<std::string>& seen = keys_.back();
    if (seen.size() >= limits_.maxObjectKeys) {
      return fail("an object has more than " + std::to_string(limits_.maxObjectKeys) + " keys");
    }
    if (std::find(seen.begin(), seen.end(), k) != seen.end()) return fail("duplicate key " + quoteForMessage(k));
    seen.push_back(k);
    return dom_.key(k);
  }
  bool end_object() {
    keys_.pop_back();
    --depth_;
    return dom_.end_object();
  }
  bool start_array(std::size_t n) { return value() && open() && dom_.start_array(n); }
  bool end_array() {
    --depth_;
    return dom_.end_array();
  }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e) {
    errorByte = position;
    error = e.what();
    return false;
  }

  std::string error;          ///< empty unless the parse failed: nlohmann's message or a limit's
  std::size_t errorByte = 0;  ///< 1-based byte of a parse error (0: use the counting iterator's)
  bool limitHit = false;      ///< the failure is one of our limits, not a syntax error

 private:
  bool fail(std::string message) {
    error = std::move(message);
    limitHit = true;
    return false;
  }
  bool value() {
    if (++values_ > limits_.maxValues) {
      return fail("more than " + std::to_string(limits_.maxValues) + " values (the most a file of this kind needs)");
    }
    return true;
  }
  bool open() {
    if (++depth_ > limits_.maxDepth) {
      return fail("nested deeper than " + std::to_string(limits_.maxDepth) + " levels");
    }
    return true;
  }

  nlohmann::detail::json_sax_dom_parser<Json> dom_;
  const JsonLimits& limits_;
  std::vector<std::vector<std::string>> keys_;  ///< keys of each open object, to refuse duplicates
  std::size_t depth_ = 0;
  std::size_t values_ = 0;
};

}  // namespace

namespace {

/// Length of the valid UTF-8 sequence starting at s[i], or 0 if it is not one (RFC 3629: no
/// overlong forms, no surrogates, nothing above U+10FFFF).
std::size_t utf8SequenceLength(std::string_view s, std::size_t i) {
  const auto b = [&](std::size_t k) { return i + k < s.size() ? static_cast<unsigned char>(s[i + k]) : 0u; };
  const unsigned c = b(0);
  if (c < 0x80) return 1;
  const auto cont = [&](std::size_t k, unsigned lo = 0x80, unsigned hi = 0xBF) { return b(k) >= lo && b(k) <= hi; };
  if (c >= 0xC2 && c <= 0xDF) return cont(1) ? 2 : 0;
  if (c == 0xE0) return cont(1, 0xA0) && cont(2) ? 3 : 0;
  if (c == 0xED) return cont(1, 0x80, 0x9F) && cont(2) ? 3 : 0;
  if (c >= 0xE1 && c <= 0xEF) return cont(1) && cont(2) ? 3 : 0;
  if (c == 0xF0) return cont(1, 0x90) && cont(2) && cont(3) ? 4 : 0;
  if (c >= 0xF1 && c <= 0xF3) return cont(1) && cont(2) && cont(3) ? 4 : 0;
  if (c == 0xF4) return cont(1, 0x80, 0x8F) && cont(2) && cont(3) ? 4 : 0;
  return 0;
}

}  // namespace

std::string quoteForMessage(std::string_view s) {
  constexpr std::size_t kMaxShown = 40;  // code points
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out = "\"";
  std::size_t shown = 0;
  std::size_t i = 0;
  while (i < s.size() && shown < kMaxShown) {
    const auto c = static_cast<unsigned char>(s[i]);
    const std::size_t n = utf8SequenceLength(s, i);
    if (n == 0 || c < 0x20 || c == 0x7F) {  // control characters and invalid bytes, escaped
      out += n == 0 ? "\\x" : "\\u00";
      out += kHex[c >> 4];
      out += kHex[c & 15];
      i += 1;
    } else {
      if (c == '"' || c == '\\') out += '\\';
      out.append(s.substr(i, n));
      i += n;
    }
    ++shown;
  }
  out += i < s.size() ? "\"…" : "\"";
  return out;
}

Expected<Json> parseJsonText(std::string_view text, std::string_view fileName, const JsonLimits& limits) {
  try {
    Json root;
    LimitedDomBuilder builder(root, limits);
    const char* seen = text.data();
    CountingIterator first{text.data(), &seen};
    CountingIterator last{text.data() + text.size(), &seen};
    if (Json::sax_parse(first, last, &builder) && builder.error.empty()) return root;
    const std::size_t byte = builder.errorByte != 0 ? builder.errorByte : static_cast<std::size_t>(seen - text.data());
    if (builder.limitHit) return Expected<Json>::failure({parseFailure(text, fileName, byte, "refused", builder.error)});
    return Expected<Json>::failure({parseFailure(text, fileName, byte, "invalid JSON", reasonOf(builder.error))});
  } catch (const std::exception& e) {  // allocation failures
    return Expected<Json>::failure({LoadError{std::string(fileName), "", std::string("cannot parse: ") + e.what()}});
  }
}

Json jsonFromFloat(float v) {
  constexpr float kExactInteger = 1 << 24;  // every integral float below this is exact in int64 and prints as such
  if (std::isfinite(v) && std::fabs(v) < kExactInteger && std::floor(v) == v) {
    return Json(static_cast<int64_t>(v));
  }
  // The shortest decimal of the float, read as a double: nlohmann then prints that decimal back.
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  double d = static_cast<double>(v);
  if (std::isfinite(v)) (void)std::from_chars(buf, r.ptr, d);
  return Json(d);
}

std::string dumpCanonicalJson(const Json& j) {
  try {
    return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
  } catch (const std::exception&) {
    return {};  // only allocation can fail here
  }
}

// ---------------------------------------------------------------------------------------------
// Species

namespace {

template <class T>
Json fieldToJson(const T& v) {
  if constexpr (std::is_same_v<T, float>) {
    return jsonFromFloat(v);
  } else if constexpr (std::is_same_v<T, Color>) {
    return Json::array({jsonFromFloat(v.r), jsonFromFloat(v.g), jsonFromFloat(v.b)});
  } else {
    static_assert(std::is_same_v<T, bool> || std::is_same_v<T, std::string>);
    return Json(v);
  }
}

template <class T>
void readField(JsonReader& reader, const Json& j, const std::string& pointer, T& out) {
  if constexpr (std::is_same_v<T, float>) {
    (void)reader.readFloat(j, pointer, out);
  } else if constexpr (std::is_same_v<T, Color>) {
    float c[3];
    if (reader.readFloats(j, pointer, c, 3)) out = Color{c[0], c[1], c[2]};
  } else if constexpr (std::is_same_v<T, bool>) {
    (void)reader.readBool(j, pointer, out);
  } else {
    static_assert(std::is_same_v<T, std::string>);
    (void)reader.readString(j, pointer, out);
  }
}

Json levelsToJson(const SpeciesParams& s) {
  Json levels = Json::array();
  for (int i = 0; i < std::clamp(s.levels, 0, kMaxLevels); ++i) {
    Json level = Json::object();
    visitLevelFields(s.level[static_cast<std::size_t>(i)],
                     [&](const auto& field, const FieldInfo& info) { level[std::string(info.key)] = fieldToJson(field); });
    levels.push_back(std::move(level));
  }
  return levels;
}

std::vector<std::string_view> levelKeys() {
  std::vector<std::string_view> keys;
  LevelParams dummy;
  visitLevelFields(dummy, [&](auto&, const FieldInfo& info) { keys.push_back(info.key); });
  return keys;
}

/// Keys of group `group` ("" = top level, where the groups themselves are keys too).
std::vector<std::string_view> speciesKeys(std::string_view group) {
  std::vector<std::string_view> keys;
  if (group.empty()) keys = {"format", "version", "levels", kCuratedSeedsInfo.key};
  SpeciesParams dummy;
  visitSpeciesFields(dummy, [&](auto&, const FieldInfo& info) {
    const std::string_view k = group.empty() ? (info.group.empty() ? info.key : info.group)
                                             : (info.group == group ? info.key : std::string_view{});
    if (!k.empty() && std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  });
  return keys;
}

}  // namespace

std::vector<std::string_view> speciesTopLevelKeys() { return speciesKeys(""); }

Json speciesToJson(const SpeciesParams& s, bool withHeader) {
  Json top = Json::object();
  if (withHeader) {
    top["format"] = kSpeciesFormat;
    top["version"] = kSpeciesVersion;
  }
  std::string_view lastGroup;
  bool levelsWritten = false;
  visitSpeciesFields(s, [&](const auto& field, const FieldInfo& info) {
    if (!levelsWritten && lastGroup == kLevelsAfterGroup && info.group != kLevelsAfterGroup) {
      top["levels"] = levelsToJson(s);
      levelsWritten = true;
    }
    lastGroup = info.group;
    // The physical response only when one of its fields differs: species of earlier builds keep their bytes.
    if (info.group == kPhysicsGroup && s.physics == SpeciesPhysics{}) return;
    if (info.group.empty()) top[std::string(info.key)] = fieldToJson(field);
    else top[std::string(info.group)][std::string(info.key)] = fieldToJson(field);
  });
  if (!levelsWritten) top["levels"] = levelsToJson(s);
  if (!s.curatedSeeds.empty()) top[std::string(kCuratedSeedsInfo.key)] = s.curatedSeeds;
  return top;
}

bool readSpeciesJson(JsonReader& reader, const Json& j, const std::string& pointer, bool requireHeader,
                     SpeciesParams& out) {
  const std::size_t errorsBefore = reader.errors().size();
  const auto failed = [&] { return reader.errors().size() != errorsBefore; };
  if (!reader.expectObject(j, pointer)) return false;
  if (requireHeader || JsonReader::find(j, "format") || JsonReader::find(j, "version")) {
    // Header pointers are relative to the species object.
    JsonReader header(reader.file());
    if (!header.readHeader(j, kSpeciesFormat, kSpeciesVersion)) {
      for (const LoadError& e : header.errors()) reader.error(pointer + e.pointer, e.message);
      return false;
    }
  }

  SpeciesParams s;  // filled aside: `out` only changes when everything is valid
  // Unknown fields, in document order.
  const std::vector<std::string_view> topKeys = speciesKeys("");
  const std::vector<std::string_view> perLevel = levelKeys();
  for (const auto& item : j.items()) {
    const std::string p = jsonPointerChild(pointer, item.key());
    if (std::find(topKeys.begin(), topKeys.end(), std::string_view(item.key())) == topKeys.end()) {
      constexpr std::array<std::string_view, 6> kForestOnly = {"animation", "camera", "species", "trees", "winds", "globalWind"};
      if (std::find(kForestOnly.begin(), kForestOnly.end(), std::string_view(item.key())) != kForestOnly.end()) {
        reader.error(p, "a forest field in a document labelled \"" + std::string(kSpeciesFormat) + "\"");
      } else {
        reader.warning(p, "unknown field, ignored");
      }
    } else if (item.key() == "levels") {
      if (item.value().is_array() && item.value().size() <= static_cast<std::size_t>(kMaxLevels)) {
        for (std::size_t i = 0; i < item.value().size(); ++i) reader.warnUnknown(item.value()[i], jsonPointerIndex(p, i), perLevel);
      }
    } else if (item.value().is_object()) {
      reader.warnUnknown(item.value(), p, speciesKeys(item.key()));
    }
  }

  // Species-wide fields; a group that is not an object is reported once.
  std::vector<std::string_view> badGroups;
  visitSpeciesFields(s, [&](auto& field, const FieldInfo& info) {
    const Json* holder = &j;
    std::string groupPointer = pointer;
    if (!info.group.empty()) {
      holder = JsonReader::find(j, info.group);
      if (!holder) return;
      groupPointer = jsonPointerChild(pointer, info.group);
      if (!holder->is_object()) {
        if (std::find(badGroups.begin(), badGroups.end(), info.group) == badGroups.end()) {
          badGroups.push_back(info.group);
          (void)reader.expectObject(*holder, groupPointer);
        }
        return;
      }
    }
    if (const Json* v = JsonReader::find(*holder, info.key)) readField(reader, *v, jsonPointerChild(groupPointer, info.key), field);
  });

  // Levels: the array length is the level count, checked before any element is read.
  if (const Json* levels = JsonReader::find(j, "levels")) {
    const std::string p = jsonPointerChild(pointer, "levels");
    if (reader.expectArray(*levels, p)) {
      if (levels->size() > static_cast<std::size_t>(kMaxLevels)) {
        reader.error(p, "must have 0 to " + std::to_string(kMaxLevels) + " entries, got " + std::to_string(levels->size()));
      } else {
        s.levels = static_cast<int>(levels->size());
        for (std::size_t i = 0; i < levels->size(); ++i) {
          const Json& level = (*levels)[i];
          const std::string lp = jsonPointerIndex(p, i);
          if (!reader.expectObject(level, lp)) continue;
          visitLevelFields(s.level[i], [&](auto& field, const FieldInfo& info) {
            if (const Json* v = JsonReader::find(level, info.key)) readField(reader, *v, jsonPointerChild(lp, info.key), field);
          });
        }
      }
    }
  }
  // The curated seed list: its length is checked before any element is read.
  if (const Json* seeds = JsonReader::find(j, kCuratedSeedsInfo.key)) {
    const std::string p = jsonPointerChild(pointer, kCuratedSeedsInfo.key);
    if (reader.expectArray(*seeds, p)) {
      if (seeds->size() > kMaxCuratedSeeds) {
        reader.error(p, "must have at most " + std::to_string(kMaxCuratedSeeds) + " seeds, got " + std::to_string(seeds->size()));
      } else {
        for (std::size_t i = 0; i < seeds->size(); ++i) {
          uint32_t seed = 0;
          if (reader.readUint32((*seeds)[i], jsonPointerIndex(p, i), seed)) s.curatedSeeds.push_back(seed);
        }
      }
    }
  }
  if (failed()) return false;

  for (const Problem& problem : validateSpecies(s)) {
    if (std::vector<LoadError>* keep = reader.speciesProblems()) {
      keep->push_back(LoadError{reader.file(), pointer + problem.pointer, problem.message});
    } else {
      reader.error(pointer + problem.pointer, problem.message);
    }
  }
  if (failed()) return false;
  out = std::move(s);
  return true;
}

Expected<SpeciesParams> readSpeciesText(std::string_view text, std::string_view fileName,
                                        std::vector<LoadError>* speciesProblems) {
  if (text.size() > kMaxSpeciesFileBytes) {
    return Expected<SpeciesParams>::failure({LoadError{std::string(fileName), "", "species is " + std::to_string(text.size()) +
                                                           " bytes, more than the " + std::to_string(kMaxSpeciesFileBytes) + " allowed"}});
  }
  Expected<Json> doc = parseJsonText(text, fileName, JsonLimits{.maxValues = kMaxSpeciesJsonValues});
  if (!doc) return Expected<SpeciesParams>::failure(doc.errors());
  try {
    JsonReader reader{std::string(fileName)};
    reader.keepSpeciesProblems(speciesProblems);
    SpeciesParams s;
    const bool ok = readSpeciesJson(reader, doc.value(), "", true, s);
    Expected<SpeciesParams> result = ok ? Expected<SpeciesParams>(std::move(s)) : Expected<SpeciesParams>::failure(reader.errors());
    result.warnings = reader.takeWarnings();
    return result;
  } catch (const std::exception& e) {  // allocation failures only: every JSON access above is checked
    return Expected<SpeciesParams>::failure({LoadError{std::string(fileName), "", std::string("cannot read: ") + e.what()}});
  }
}

}  // namespace seedwood::core
