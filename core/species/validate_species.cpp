#include "species/validate_species.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <type_traits>

#include "species/param_table.h"

namespace seedwood::core {

namespace {

/// Shortest round-trip text of `v`: plain digits in [1e-4, 1e15) ("100000", "0.01"), else scientific.
template <class T>
std::string shortestText(T v) {
  char buf[64];
  const T a = v < 0 ? -v : v;
  const bool plain = a == 0 || (a >= T(1e-4) && a < T(1e15));
  const auto r = plain ? std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed)
                       : std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace

std::string formatFloat(float v) { return shortestText(v); }

std::string formatDouble(double v) { return shortestText(v); }

std::size_t utf8Length(const std::string& s) {
  return static_cast<std::size_t>(
      std::count_if(s.begin(), s.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

namespace {

std::string fieldPointer(const FieldInfo& info) {
  return info.group.empty() ? "/" + std::string(info.key) : "/" + std::string(info.group) + "/" + std::string(info.key);
}

std::string levelPointer(int level, std::string_view key) {
  return "/levels/" + std::to_string(level) + "/" + std::string(key);
}

std::string rangeText(const FieldInfo& info) {
  return "[" + formatDouble(info.min) + ", " + formatDouble(info.max) + "]";
}

void checkNumber(float v, const FieldInfo& info, const std::string& pointer, std::vector<Problem>& out) {
  if (!std::isfinite(v)) {
    out.push_back({pointer, "must be a finite number in " + rangeText(info) + ", got " + formatFloat(v)});
  } else if (v < static_cast<float>(info.min) || v > static_cast<float>(info.max)) {
    // In float, as the value is stored: a documented bound such as 0.005 reads back from a file as
    // 0.005f, which is below the double 0.005 (the float nearest to it is 0.004999999888).
    out.push_back({pointer, "must be in " + rangeText(info) + ", got " + formatFloat(v)});
  }
}

/// Checks one table field of any type the table uses.
template <class T>
void checkField(const T& field, const FieldInfo& info, const std::string& pointer, std::vector<Problem>& out) {
  if constexpr (std::is_same_v<T, float>) {
    checkNumber(field, info, pointer, out);
  } else if constexpr (std::is_same_v<T, Color>) {
    checkNumber(field.r, info, pointer + "/0", out);
    checkNumber(field.g, info, pointer + "/1", out);
    checkNumber(field.b, info, pointer + "/2", out);
  } else if constexpr (std::is_same_v<T, std::string>) {
    const std::size_t n = utf8Length(field);
    if (n > static_cast<std::size_t>(info.max)) {
      out.push_back({pointer, "must be at most " + formatDouble(info.max) + " characters, got " + std::to_string(n)});
    }
  } else {
    static_assert(std::is_same_v<T, bool>, "param_table.h uses a type validateSpecies does not know");
  }
}

/// "2.4e7" above a million, the exact integer below.
std::string formatCount(double v) {
  if (v < 1e6) return std::to_string(static_cast<long long>(v));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1e", v);  // "2.4e+07"
  std::string s(buf);
  const std::size_t e = s.find('e');
  std::string exponent = s.substr(e + 1);
  if (!exponent.empty() && exponent[0] == '+') exponent.erase(0, 1);
  exponent.erase(0, std::min(exponent.find_first_not_of('0'), exponent.size() - 1));
  return s.substr(0, e) + "e" + exponent;
}

// The per-mother bounds are computed in float, like the parameters, so that 60 children with
// noise 0.15 give ceil(61 + 9) = 70 rather than 71 from 0.15f's binary expansion.

/// Upper bound of the children of one mother at level index j (depth j + 1).
double maxChildren(const LevelParams& l, float noiseAmplitude) {
  return std::ceil(static_cast<double>(l.children + l.childrenVar + noiseAmplitude * l.children));
}

int usedLevels(const SpeciesParams& s) { return std::clamp(s.levels, 0, kMaxLevels); }

std::string explosionMessage(const SpeciesParams& s, std::string_view what, double count, double limit,
                             bool blameLeaves) {
  std::string culprits;
  if (blameLeaves && s.leavesPerBranch > 0) culprits = "/leaves/perBranch (" + formatFloat(s.leavesPerBranch) + ")";
  for (int j = 0; j < usedLevels(s); ++j) {
    if (maxChildren(s.level[j], s.noiseAmplitude) <= 1) continue;
    if (!culprits.empty()) culprits += ", ";
    culprits += levelPointer(j, "children") + " (" + formatFloat(s.level[j].children) + ")";
  }
  std::string msg = "this species would make up to " + formatCount(count) + " " + std::string(what) + " (limit " +
                    formatDouble(limit) + "): lower ";
  if (!culprits.empty()) msg += culprits + " or ";
  return msg + "the number of levels (" + std::to_string(s.levels) + ")";
}

}  // namespace

SpeciesCounts estimateMaxCounts(const SpeciesParams& s) {
  double branches = 1;
  double atDepth = 1;   // branches at the current depth in the fullest tree
  double terminal = 1;  // most terminal branches: the deepest non-empty depth
  for (int j = 0; j < usedLevels(s); ++j) {
    atDepth *= std::max(0.0, maxChildren(s.level[j], s.noiseAmplitude));
    branches += atDepth;
    if (atDepth > 0) terminal = atDepth;
  }
  const double perTwig = std::max(0.0, std::ceil(static_cast<double>(s.leavesPerBranch * (1 + s.noiseAmplitude))));
  SpeciesCounts c;
  c.branches = branches;
  c.leaves = terminal * perTwig;
  c.vertices = c.branches * 9 * 5 + c.leaves * 4;
  c.triangles = c.branches * 64 + c.leaves * 2;
  return c;
}

namespace {

/// At most kMaxCuratedSeeds, no seed twice (values are uint32, the table's whole range).
void checkCuratedSeeds(const std::vector<uint32_t>& seeds, std::vector<Problem>& out) {
  const std::string pointer = "/" + std::string(kCuratedSeedsInfo.key);
  if (seeds.size() > kMaxCuratedSeeds) {
    out.push_back({pointer, "must have at most " + std::to_string(kMaxCuratedSeeds) + " seeds, got " +
                                std::to_string(seeds.size())});
    return;
  }
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    for (std::size_t k = 0; k < i; ++k) {
      if (seeds[k] != seeds[i]) continue;
      out.push_back({pointer + "/" + std::to_string(i), "duplicate seed " + std::to_string(seeds[i]) + " (also at " +
                                                            pointer + "/" + std::to_string(k) + ")"});
      break;
    }
  }
}

}  // namespace

std::vector<Problem> validateSpecies(const SpeciesParams& s) {
  std::vector<Problem> out;
  visitSpeciesFields(s, [&](const auto& field, const FieldInfo& info) { checkField(field, info, fieldPointer(info), out); });

  if (s.levels < 0 || s.levels > kMaxLevels) {
    out.push_back({"/levels", "must have 0 to " + std::to_string(kMaxLevels) + " entries, got " + std::to_string(s.levels)});
  }
  for (int j = 0; j < usedLevels(s); ++j) {
    const LevelParams& l = s.level[j];
    visitLevelFields(l, [&](const auto& field, const FieldInfo& info) {
      checkField(field, info, levelPointer(j, info.key), out);
      if (&field != static_cast<const void*>(&l.insertMax)) return;
      const auto rangeProblem = [&](std::string_view key) {
        return std::any_of(out.begin(), out.end(), [&](const Problem& p) { return p.pointer == levelPointer(j, key); });
      };
      if (l.insertMax < l.insertMin && !rangeProblem("insertMin") && !rangeProblem("insertMax")) {
        out.push_back({levelPointer(j, info.key),
                       "must be at least insertMin (" + formatFloat(l.insertMin) + "), got " + formatFloat(l.insertMax)});
      }
    });
  }
  checkCuratedSeeds(s.curatedSeeds, out);
  if (!out.empty()) return out;  // the bound is only meaningful over valid fields

  const SpeciesCounts c = estimateMaxCounts(s);
  if (c.branches > kMaxBranches) {
    out.push_back({"/levels", explosionMessage(s, "branches", c.branches, kMaxBranches, false)});
  } else if (c.leaves > kMaxLeaves) {
    out.push_back({"/levels", explosionMessage(s, "leaves", c.leaves, kMaxLeaves, true)});
  } else if (c.vertices > kMaxVertices) {
    out.push_back({"/levels", explosionMessage(s, "vertices", c.vertices, kMaxVertices, true)});
  }
  return out;
}

}  // namespace seedwood::core
