#include "io/seed_pack.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>

#include <zlib.h>

#include "io/read_text_file.h"
#include "io/byte_reader.h"
#include "io/byte_writer.h"
#include "io/forest_io.h"
#include "io/species_binary.h"
#include "io/species_io.h"

namespace seedwood::core {

namespace {

constexpr uint8_t kFlagDeflate = 1;
/// deflate cannot expand data more than this (zlib's technical details: 1032:1).
constexpr std::size_t kMaxDeflateRatio = 1032;
/// Column modes of the tree table: 0..6 decimal digits (mantissa deltas follow), raw bits, constant.
constexpr uint8_t kColumnRaw = 7;
constexpr uint8_t kColumnConstant = 8;
constexpr double kPow10[kMaxDecimalDigits + 1] = {1, 10, 100, 1e3, 1e4, 1e5, 1e6};
/// The smallest encodings, for counts that must fit the bytes left (ByteReader::count).
constexpr std::size_t kMinSpeciesEntryBytes = 4;  // id (2), source (1), reference (1)
constexpr std::size_t kMinTreeBytes = 2;          // species index and seed delta; constant columns take 0
constexpr std::size_t kMinWindBytes = 15;         // name, kind, 9 numbers, interpolation, wrap, speed, key count
constexpr std::size_t kMinKeyBytes = 3;

void putU32(std::vector<std::byte>& out, std::size_t at, uint32_t v) {
  for (int i = 0; i < 4; ++i) out[at + static_cast<std::size_t>(i)] = static_cast<std::byte>(v >> (8 * i));
}
uint32_t getU32(std::span<const std::byte> in, std::size_t at) {
  uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<uint32_t>(in[at + static_cast<std::size_t>(i)]) << (8 * i);
  return v;
}
std::span<const uint8_t> asU8(std::span<const std::byte> b) { return {reinterpret_cast<const uint8_t*>(b.data()), b.size()}; }

/// CRC-32 (zlib) of the header fields after the magic (bytes 4..13) and the stored payload.
uint32_t packChecksum(std::span<const std::byte> header, std::span<const uint8_t> stored) {
  uLong crc = ::crc32(0L, Z_NULL, 0);
  crc = ::crc32(crc, reinterpret_cast<const Bytef*>(header.data()) + 4, 10);
  crc = ::crc32(crc, stored.data(), static_cast<uInt>(stored.size()));
  return static_cast<uint32_t>(crc);
}

std::vector<uint8_t> deflateRaw(std::span<const uint8_t> in) {
  z_stream zs{};
  if (deflateInit2(&zs, 9, Z_DEFLATED, -15, 9, Z_DEFAULT_STRATEGY) != Z_OK) return {};
  std::vector<uint8_t> out(deflateBound(&zs, static_cast<uLong>(in.size())));
  zs.next_in = const_cast<Bytef*>(in.data());
  zs.avail_in = static_cast<uInt>(in.size());
  zs.next_out = out.data();
  zs.avail_out = static_cast<uInt>(out.size());
  const int rc = deflate(&zs, Z_FINISH);
  out.resize(zs.total_out);
  deflateEnd(&zs);
  return rc == Z_STREAM_END ? out : std::vector<uint8_t>{};
}

/// Inflates exactly out.size() bytes from all of `in`; false with a reason otherwise.
bool inflateRaw(std::span<const uint8_t> in, std::vector<uint8_t>& out, std::string& why) {
  z_stream zs{};
  if (inflateInit2(&zs, -15) != Z_OK) {
    why = "cannot start inflating";
    return false;
  }
  zs.next_in = const_cast<Bytef*>(in.data());
  zs.avail_in = static_cast<uInt>(in.size());
  zs.next_out = out.data();
  zs.avail_out = static_cast<uInt>(out.size());
  const int rc = inflate(&zs, Z_FINISH);
  const std::size_t produced = zs.total_out, consumed = zs.total_in;
  const char* msg = zs.msg;
  inflateEnd(&zs);
  if (rc == Z_STREAM_END && produced == out.size() && consumed == in.size()) return true;
  if (rc == Z_STREAM_END && consumed != in.size()) why = std::to_string(in.size() - consumed) + " bytes after the deflate stream";
  else if (rc == Z_STREAM_END || rc == Z_BUF_ERROR) why = "the deflated payload does not inflate to the " + std::to_string(out.size()) + " bytes the header gives";
  else why = std::string("invalid deflate data") + (msg ? std::string(" (") + msg + ")" : std::string());
  return false;
}

// ---------------------------------------------------------------------------------------------
// Species file names

bool plainFileName(const std::string& id) {
  if (id.empty() || id.size() > 64 || id[0] == '.') return false;
  return std::all_of(id.begin(), id.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.';
  });
}

std::vector<std::string> speciesPaths(const std::vector<std::string>& ids, const std::vector<bool>& fromFile) {
  std::vector<std::string> out(ids.size());
  std::vector<std::string> used;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (!fromFile[i]) continue;
    const std::string stem = plainFileName(ids[i]) ? ids[i] : "species-" + std::to_string(i);
    std::string name = stem;
    for (int k = 2; std::find(used.begin(), used.end(), name) != used.end(); ++k) name = stem + "-" + std::to_string(k);
    used.push_back(name);
    out[i] = "species/" + name + ".json";
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Writing

void writeColumn(ByteWriter& w, const std::vector<float>& values) {
  const auto same = [&](float v) { return std::bit_cast<uint32_t>(v) == std::bit_cast<uint32_t>(values[0]); };
  if (std::all_of(values.begin(), values.end(), same)) {
    w.u8(kColumnConstant);
    w.decimalFloat(values[0]);
    return;
  }
  int digits = 0;
  bool raw = false;
  for (const float v : values) {
    const DecimalFloat d = toDecimalFloat(v);
    if (d.digits < 0) raw = true;
    digits = std::max(digits, d.digits);
  }
  std::vector<int64_t> mantissas;
  for (const float v : values) {
    if (raw) break;
    const DecimalFloat d = toDecimalFloat(v);
    const double m = static_cast<double>(d.mantissa) * kPow10[digits - d.digits];
    if (std::fabs(m) > static_cast<double>(kMaxDecimalMantissa)) raw = true;
    else mantissas.push_back(static_cast<int64_t>(m));
  }
  if (raw) {
    w.u8(kColumnRaw);
    for (const float v : values) w.u32(std::bit_cast<uint32_t>(v));
    return;
  }
  w.u8(static_cast<uint8_t>(digits));
  int64_t previous = 0;
  for (const int64_t m : mantissas) {
    w.svarint(m - previous);
    previous = m;
  }
}

void writeVec(ByteWriter& w, const float* v, int n) {
  for (int i = 0; i < n; ++i) w.decimalFloat(v[i]);
}

}  // namespace

bool isSeedPack(std::span<const std::byte> bytes) {
  return bytes.size() >= 4 && std::memcmp(bytes.data(), kPackMagic, 4) == 0;
}

std::string packedSpeciesPath(const ForestDesc& f, std::size_t index) {
  std::vector<std::string> ids;
  std::vector<bool> fromFile;
  for (const SpeciesEntry& e : f.species) {
    ids.push_back(e.id);
    fromFile.push_back(!e.path.empty());
  }
  return index < ids.size() ? speciesPaths(ids, fromFile)[index] : std::string();
}

std::vector<UnpackedFile> unpackedFiles(const ForestDesc& f, const std::string& forestFileName) {
  ForestDesc out = f;
  std::vector<UnpackedFile> files(1);
  for (std::size_t i = 0; i < out.species.size(); ++i) {
    if (out.species[i].path.empty()) continue;
    out.species[i].path = packedSpeciesPath(f, i);
    files.push_back({out.species[i].path, writeSpecies(out.species[i].params)});
  }
  files[0] = {forestFileName, writeForest(out)};
  return files;
}

std::vector<uint8_t> packPayload(const ForestDesc& f) {
  ByteWriter w;
  w.string(f.name);
  w.u8(static_cast<uint8_t>(f.animationMode));
  const Camera& c = f.camera;
  writeVec(w, &c.target.x, 3);
  for (const float v : {c.yaw, c.pitch, c.distance, c.fovY}) w.decimalFloat(v);

  w.varint(f.species.size());
  std::vector<std::vector<uint8_t>> blobs;
  for (const SpeciesEntry& e : f.species) {
    w.string(e.id);
    w.u8(e.path.empty() ? 0 : 1);
    std::vector<uint8_t> blob = encodeSpeciesBinary(e.params);
    const auto it = std::find(blobs.begin(), blobs.end(), blob);
    w.varint(static_cast<uint64_t>(it - blobs.begin()));
    if (it == blobs.end()) {
      w.varint(blob.size());
      w.bytes(blob.data(), blob.size());
      blobs.push_back(std::move(blob));
    }
  }

  w.varint(f.trees.size());
  if (!f.trees.empty()) {
    for (const TreeInstance& t : f.trees) w.varint(t.species);
    int64_t previous = 0;
    for (const TreeInstance& t : f.trees) {
      w.svarint(static_cast<int64_t>(t.seed) - previous);
      previous = t.seed;
    }
    std::vector<float> column(f.trees.size());
    const auto emit = [&](auto get) {
      std::transform(f.trees.begin(), f.trees.end(), column.begin(), get);
      writeColumn(w, column);
    };
    emit([](const TreeInstance& t) { return t.transform.position.x; });
    emit([](const TreeInstance& t) { return t.transform.position.y; });
    emit([](const TreeInstance& t) { return t.transform.position.z; });
    emit([](const TreeInstance& t) { return t.transform.yaw; });
    emit([](const TreeInstance& t) { return t.transform.scale; });
  }

  w.varint(f.winds.size());
  for (const WindPrimitive& wp : f.winds) {
    w.string(wp.name);
    w.u8(static_cast<uint8_t>(wp.kind));
    w.decimalFloat(wp.radius);
    writeVec(w, &wp.force.x, 3);
    for (const float v : {wp.pulsation, wp.phase, wp.edgeSoftness, wp.mean, wp.turbulence}) w.decimalFloat(v);
    w.u8(static_cast<uint8_t>(wp.trajectory.interpolation));
    w.u8(static_cast<uint8_t>(wp.trajectory.wrap));
    w.decimalFloat(wp.trajectory.speed);
    w.varint(wp.trajectory.keys.size());
    for (const TrajectoryKey& k : wp.trajectory.keys) {
      w.decimalFloat(k.time);
      writeVec(w, &k.center.x, 2);
    }
  }

  const GlobalWind& g = f.globalWind;
  w.u8(g.enabled ? 1 : 0);
  writeVec(w, &g.force.x, 3);
  for (const float v : {g.gustAmplitude, g.gustPulsation, g.turbulence}) w.decimalFloat(v);
  return std::move(w.data());
}

std::vector<std::byte> sealPack(std::span<const uint8_t> payload, PackCompression compression) {
  std::vector<uint8_t> deflated;
  if (compression == PackCompression::Auto) deflated = deflateRaw(payload);
  const bool useDeflate = !deflated.empty() && deflated.size() < payload.size();
  const std::span<const uint8_t> stored = useDeflate ? std::span<const uint8_t>(deflated) : payload;

  std::vector<std::byte> out(kPackHeaderBytes + stored.size());
  std::memcpy(out.data(), kPackMagic, 4);
  out[4] = static_cast<std::byte>(kPackVersion);
  out[5] = static_cast<std::byte>(useDeflate ? kFlagDeflate : 0);
  putU32(out, 6, static_cast<uint32_t>(payload.size()));
  putU32(out, 10, static_cast<uint32_t>(stored.size()));
  putU32(out, 14, packChecksum(out, stored));
  if (!stored.empty()) std::memcpy(out.data() + kPackHeaderBytes, stored.data(), stored.size());
  return out;
}

std::vector<std::byte> writePack(const ForestDesc& f, PackCompression compression) {
  return sealPack(packPayload(f), compression);
}

PackHeader readPackHeader(std::span<const std::byte> bytes) {
  PackHeader h;
  if (bytes.size() < kPackHeaderBytes || !isSeedPack(bytes)) return h;
  h.ok = true;
  h.version = static_cast<int>(bytes[4]);
  h.deflated = (static_cast<uint8_t>(bytes[5]) & kFlagDeflate) != 0;
  h.payloadBytes = getU32(bytes, 6);
  h.storedBytes = getU32(bytes, 10);
  return h;
}

// ---------------------------------------------------------------------------------------------
// Reading

namespace {

/// An inclusive range, or (lo, hi] when `lowOpen`.
struct Range {
  double lo;
  double hi;
  bool lowOpen = false;
};
constexpr Range kCoordinate{-kMaxCoordinate, kMaxCoordinate};

std::string formatNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

/// Reads the payload's values with the forest file's range checks.
struct PayloadReader {
  ByteReader& r;

  bool number(float& out, const std::string& p, Range range) {
    const std::size_t at = r.offset();
    float v = 0;
    if (!r.decimalFloat(v, p)) return false;
    const bool ok = (range.lowOpen ? v > range.lo : v >= range.lo) && v <= range.hi;
    if (!ok) {
      return r.failAt(at, p, "must be in " + std::string(range.lowOpen ? "(" : "[") + formatNumber(range.lo) + ", " +
                                 formatNumber(range.hi) + "], got " + formatNumber(v));
    }
    out = v;
    return true;
  }
  void vec(float* out, int n, const std::string& p, Range range) {
    for (int i = 0; i < n; ++i) (void)number(out[i], p + "/" + std::to_string(i), range);
  }
  template <class E>
  void enumeration(E& out, uint8_t n, const std::string& p) {
    uint8_t v = 0;
    if (r.choice(v, n, p)) out = static_cast<E>(v);
  }
  void name(std::string& out, const std::string& p) { (void)r.string(out, kMaxNameLength, p); }

  /// One column of the tree table (`field` is the key under /trees/N, e.g. "position/0").
  void column(std::vector<TreeInstance>& trees, std::string_view field, Range range, float& (*slot)(TreeInstance&)) {
    const std::string p0 = "/trees/0/" + std::string(field);
    const std::size_t modeAt = r.offset();
    uint8_t mode = 0;
    if (!r.u8(mode, "/trees")) return;
    if (mode > kColumnConstant) {
      (void)r.failAt(modeAt, "/trees", "unknown column mode " + std::to_string(mode) + " for " + std::string(field));
      return;
    }
    if (mode == kColumnConstant) {
      float v = 0;
      if (!number(v, p0, range)) return;
      for (TreeInstance& t : trees) slot(t) = v;
      return;
    }
    int maxDigits = 0;
    bool anyRaw = false, allSame = true;
    int64_t m = 0;
    for (std::size_t i = 0; i < trees.size() && r.ok(); ++i) {
      const std::string p = "/trees/" + std::to_string(i) + "/" + std::string(field);
      const std::size_t at = r.offset();
      float v = 0;
      if (mode == kColumnRaw) {
        uint32_t bits = 0;
        if (!r.u32(bits, p)) return;
        v = std::bit_cast<float>(bits);
        anyRaw = anyRaw || toDecimalFloat(v).digits < 0;
      } else {
        int64_t delta = 0;
        if (!r.svarint(delta, p)) return;
        if (delta > 2 * kMaxDecimalMantissa || delta < -2 * kMaxDecimalMantissa || std::abs(m + delta) > kMaxDecimalMantissa) {
          (void)r.failAt(at, p, "number out of the decimal range");
          return;
        }
        m += delta;
        v = fromDecimalFloat(m, mode);
        const DecimalFloat d = toDecimalFloat(v);
        if (d.digits < 0 || static_cast<double>(d.mantissa) * kPow10[mode - d.digits] != static_cast<double>(m)) {
          (void)r.failAt(at, p, "non-canonical number");
          return;
        }
        maxDigits = std::max(maxDigits, d.digits);
      }
      const bool inRange = (range.lowOpen ? v > range.lo : v >= range.lo) && v <= range.hi;
      if (!inRange) {
        (void)r.failAt(at, p, "must be in " + std::string(range.lowOpen ? "(" : "[") + formatNumber(range.lo) + ", " +
                                  formatNumber(range.hi) + "], got " + formatNumber(v));
        return;
      }
      if (i > 0 && std::bit_cast<uint32_t>(v) != std::bit_cast<uint32_t>(slot(trees[0]))) allSame = false;
      slot(trees[i]) = v;
    }
    if (!r.ok()) return;
    if (allSame || (mode == kColumnRaw && !anyRaw) || (mode < kColumnRaw && maxDigits != mode)) {
      (void)r.failAt(modeAt, "/trees", "non-canonical column mode " + std::to_string(mode) + " for " + std::string(field));
    }
  }
};

float& slotX(TreeInstance& t) { return t.transform.position.x; }
float& slotY(TreeInstance& t) { return t.transform.position.y; }
float& slotZ(TreeInstance& t) { return t.transform.position.z; }
float& slotYaw(TreeInstance& t) { return t.transform.yaw; }
float& slotScale(TreeInstance& t) { return t.transform.scale; }

/// Parses the inflated payload; species decoding errors come back in `speciesErrors`.
ForestDesc readPayload(ByteReader& r, const std::string& file, const std::string& where, std::vector<LoadError>& speciesErrors) {
  PayloadReader pr{r};
  ForestDesc f;
  pr.name(f.name, "/name");
  pr.enumeration(f.animationMode, 2, "/animation");
  Camera& c = f.camera;
  pr.vec(&c.target.x, 3, "/camera/target", kCoordinate);
  (void)pr.number(c.yaw, "/camera/yaw", kCoordinate);
  (void)pr.number(c.pitch, "/camera/pitch", {-89, 89});
  (void)pr.number(c.distance, "/camera/distance", {0, kMaxCoordinate, true});
  (void)pr.number(c.fovY, "/camera/fovY", {5, 120});

  std::size_t speciesCount = 0;
  if (r.count(speciesCount, kMaxForestSpecies, kMinSpeciesEntryBytes, "/species")) f.species.resize(speciesCount);
  std::vector<std::vector<uint8_t>> blobs;
  std::vector<SpeciesParams> blobParams;
  std::vector<bool> fromFile(speciesCount, false);
  for (std::size_t i = 0; i < speciesCount && r.ok(); ++i) {
    const std::string p = "/species/" + std::to_string(i);
    SpeciesEntry& e = f.species[i];
    const std::size_t idAt = r.offset();
    pr.name(e.id, p + "/id");
    if (r.ok() && e.id.empty()) (void)r.failAt(idAt, p + "/id", "must not be empty");
    for (std::size_t k = 0; k < i && r.ok(); ++k) {
      if (f.species[k].id == e.id) (void)r.failAt(idAt, p + "/id", "duplicate species id \"" + e.id + "\" (also /species/" + std::to_string(k) + ")");
    }
    uint8_t source = 0;
    if (r.choice(source, 2, p + "/path")) fromFile[i] = source == 1;
    const std::size_t refAt = r.offset();
    std::size_t ref = 0;
    if (!r.count(ref, blobs.size(), 0, p + "/params")) break;
    if (ref == blobs.size()) {
      std::size_t size = 0;
      std::span<const uint8_t> blob;
      if (!r.count(size, kMaxSpeciesBinaryBytes, 1, p + "/params") || !r.bytes(blob, size, p + "/params")) break;
      Expected<SpeciesParams> sp = decodeSpeciesBinary(blob, file);
      if (!sp) {
        for (const LoadError& err : sp.errors()) {
          speciesErrors.push_back(LoadError{file, p + "/params" + err.pointer,
                                            "in the binary species at " + where + std::to_string(refAt) + ": " + err.message});
        }
        break;
      }
      if (std::find(blobs.begin(), blobs.end(), std::vector<uint8_t>(blob.begin(), blob.end())) != blobs.end()) {
        (void)r.failAt(refAt, p + "/params", "the same binary species is stored twice");
        break;
      }
      blobs.emplace_back(blob.begin(), blob.end());
      blobParams.push_back(std::move(sp).value());
    }
    e.params = blobParams[ref];
  }
  if (!speciesErrors.empty()) return f;
  {
    std::vector<std::string> ids;
    for (const SpeciesEntry& e : f.species) ids.push_back(e.id);
    const std::vector<std::string> paths = speciesPaths(ids, fromFile);
    for (std::size_t i = 0; i < f.species.size(); ++i) f.species[i].path = paths[i];
  }

  std::size_t treeCount = 0;
  if (r.count(treeCount, kMaxTrees, kMinTreeBytes, "/trees")) f.trees.resize(treeCount);
  for (std::size_t i = 0; i < treeCount && r.ok(); ++i) {
    const std::string p = "/trees/" + std::to_string(i) + "/species";
    const std::size_t at = r.offset();
    uint64_t s = 0;
    if (r.varint(s, p) && s >= speciesCount) {
      (void)r.failAt(at, p, "species index " + std::to_string(s) + " out of range: the pack has " + std::to_string(speciesCount) + " species");
    }
    f.trees[i].species = static_cast<uint32_t>(s);
  }
  int64_t seed = 0;
  for (std::size_t i = 0; i < treeCount && r.ok(); ++i) {
    const std::string p = "/trees/" + std::to_string(i) + "/seed";
    const std::size_t at = r.offset();
    int64_t delta = 0;
    if (!r.svarint(delta, p)) break;
    if (delta < -int64_t{0xFFFFFFFF} || delta > int64_t{0xFFFFFFFF} || seed + delta < 0 || seed + delta > int64_t{0xFFFFFFFF}) {
      (void)r.failAt(at, p, "seed out of [0, 4294967295]");
      break;
    }
    seed += delta;
    f.trees[i].seed = static_cast<uint32_t>(seed);
  }
  if (treeCount > 0 && r.ok()) {
    pr.column(f.trees, "position/0", kCoordinate, slotX);
    pr.column(f.trees, "position/1", kCoordinate, slotY);
    pr.column(f.trees, "position/2", kCoordinate, slotZ);
    pr.column(f.trees, "yaw", kCoordinate, slotYaw);
    pr.column(f.trees, "scale", {0, kMaxTreeScale, true}, slotScale);
  }

  std::size_t windCount = 0;
  if (r.count(windCount, kMaxWinds, kMinWindBytes, "/winds")) f.winds.resize(windCount);
  for (std::size_t i = 0; i < windCount && r.ok(); ++i) {
    const std::string p = "/winds/" + std::to_string(i);
    WindPrimitive& w = f.winds[i];
    pr.name(w.name, p + "/name");
    pr.enumeration(w.kind, 3, p + "/kind");
    (void)pr.number(w.radius, p + "/radius", {0, kMaxWindRadius, true});
    pr.vec(&w.force.x, 3, p + "/force", kCoordinate);
    (void)pr.number(w.pulsation, p + "/pulsation", {0, kMaxPulsation});
    (void)pr.number(w.phase, p + "/phase", kCoordinate);
    (void)pr.number(w.edgeSoftness, p + "/edgeSoftness", {0, 1});
    (void)pr.number(w.mean, p + "/mean", kCoordinate);
    (void)pr.number(w.turbulence, p + "/turbulence", {0, kMaxTurbulence});
    const std::string tp = p + "/trajectory";
    pr.enumeration(w.trajectory.interpolation, 2, tp + "/interpolation");
    pr.enumeration(w.trajectory.wrap, 2, tp + "/wrap");
    (void)pr.number(w.trajectory.speed, tp + "/speed", {0, kMaxTrajectorySpeed});
    std::size_t keyCount = 0;
    if (r.count(keyCount, kMaxTrajectoryKeys, kMinKeyBytes, tp + "/keys")) w.trajectory.keys.resize(keyCount);
    for (std::size_t k = 0; k < keyCount && r.ok(); ++k) {
      const std::string kp = tp + "/keys/" + std::to_string(k);
      TrajectoryKey& key = w.trajectory.keys[k];
      const std::size_t at = r.offset();
      if (pr.number(key.time, kp + "/t", kCoordinate) && k > 0 && !(key.time > w.trajectory.keys[k - 1].time)) {
        (void)r.failAt(at, kp + "/t", "keys must be sorted by time: expected more than " + formatNumber(w.trajectory.keys[k - 1].time) +
                                          ", got " + formatNumber(key.time));
      }
      pr.vec(&key.center.x, 2, kp + "/center", kCoordinate);
    }
  }

  GlobalWind& g = f.globalWind;
  uint8_t enabled = 0;
  if (r.choice(enabled, 2, "/globalWind/enabled")) g.enabled = enabled != 0;
  pr.vec(&g.force.x, 3, "/globalWind/force", kCoordinate);
  (void)pr.number(g.gustAmplitude, "/globalWind/gustAmplitude", {0, kMaxTurbulence});
  (void)pr.number(g.gustPulsation, "/globalWind/gustPulsation", {0, kMaxPulsation});
  (void)pr.number(g.turbulence, "/globalWind/turbulence", {0, kMaxTurbulence});
  if (r.ok() && !r.atEnd()) (void)r.fail("", std::to_string(r.remaining()) + " unexpected bytes after the global wind");
  return f;
}

}  // namespace

Expected<ForestDesc> loadPack(std::span<const std::byte> bytes, std::string_view name) {
  const std::string file(name);
  const auto fail = [&](std::string pointer, std::string message) {
    return Expected<ForestDesc>::failure({LoadError{file, std::move(pointer), std::move(message)}});
  };
  try {
    if (bytes.size() > kMaxPackBytes) {
      return fail("", "seed pack is " + std::to_string(bytes.size()) + " bytes, more than the " + std::to_string(kMaxPackBytes) + " allowed");
    }
    const std::size_t magicBytes = std::min<std::size_t>(bytes.size(), 4);
    if (std::memcmp(bytes.data(), kPackMagic, magicBytes) != 0) return fail("", "byte 0: not a seed pack (wrong magic, expected \"SWPK\")");
    if (bytes.size() < kPackHeaderBytes) {
      return fail("", "byte " + std::to_string(bytes.size()) + ": truncated: a seed pack starts with an " +
                          std::to_string(kPackHeaderBytes) + "-byte header, got " + std::to_string(bytes.size()) + " bytes");
    }
    const PackHeader h = readPackHeader(bytes);
    if (h.version == 0 || h.version > kPackVersion) {
      return fail("", "byte 4: format version " + std::to_string(h.version) + (h.version > kPackVersion ? " is newer than" : " is not known to") +
                          " this build, which reads version " + std::to_string(kPackVersion));
    }
    if ((static_cast<uint8_t>(bytes[5]) & ~kFlagDeflate) != 0) {
      return fail("", "byte 5: unknown flags " + std::to_string(static_cast<unsigned>(bytes[5])));
    }
    if (h.payloadBytes > kMaxPackPayloadBytes) {
      return fail("", "byte 6: payload of " + std::to_string(h.payloadBytes) + " bytes, more than the " +
                          std::to_string(kMaxPackPayloadBytes) + " allowed");
    }
    const std::size_t present = bytes.size() - kPackHeaderBytes;
    if (h.storedBytes != present) {
      return fail("", "byte 10: the header gives " + std::to_string(h.storedBytes) + " payload bytes, the pack has " +
                          std::to_string(present) + (h.storedBytes > present ? " (truncated)" : " (trailing bytes)"));
    }
    const std::span<const uint8_t> stored = asU8(bytes.subspan(kPackHeaderBytes));
    if (const uint32_t computed = packChecksum(bytes, stored), saved = getU32(bytes, 14); computed != saved) {
      char buf[128];
      std::snprintf(buf, sizeof buf, "byte 14: checksum mismatch (stored %08x, computed %08x): the pack is corrupted", saved, computed);
      return fail("", buf);
    }
    std::vector<uint8_t> inflated;
    std::span<const uint8_t> payload = stored;
    std::size_t base = kPackHeaderBytes;
    if (h.deflated) {
      if (h.payloadBytes > h.storedBytes * kMaxDeflateRatio) {
        return fail("", "byte 6: a payload of " + std::to_string(h.payloadBytes) + " bytes cannot come from " +
                            std::to_string(h.storedBytes) + " deflated bytes");
      }
      inflated.resize(h.payloadBytes);
      std::string why;
      if (!inflateRaw(stored, inflated, why)) return fail("", "byte " + std::to_string(kPackHeaderBytes) + ": " + why);
      payload = inflated;
      base = 0;
    } else if (h.payloadBytes != h.storedBytes) {
      return fail("", "byte 6: an uncompressed payload of " + std::to_string(h.storedBytes) + " bytes, the header gives " +
                          std::to_string(h.payloadBytes));
    }

    ByteReader r(payload, base);
    std::vector<LoadError> speciesErrors;
    const std::string where = h.deflated ? "inflated payload byte " : "byte ";
    ForestDesc f = readPayload(r, file, where, speciesErrors);
    if (!speciesErrors.empty()) return Expected<ForestDesc>::failure(std::move(speciesErrors));
    if (const auto& e = r.error()) return fail(e->pointer, where + std::to_string(e->offset) + ": " + e->message);
    return f;
  } catch (const std::exception& e) {  // allocation failures only: every size is checked first
    return fail("", std::string("cannot read: ") + e.what());
  }
}

Expected<ForestDesc> loadPackFile(const std::string& path) {
  Expected<std::string> text = readTextFile(path, kMaxPackBytes);
  if (!text) return Expected<ForestDesc>::failure(text.errors());
  const std::string& s = text.value();
  return loadPack(std::span<const std::byte>(reinterpret_cast<const std::byte*>(s.data()), s.size()), path);
}

}  // namespace seedwood::core
