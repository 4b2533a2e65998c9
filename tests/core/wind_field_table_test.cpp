// The wind field table (core/io/wind_field_table.h) drives the forest loader, the writer and the generated
// reference: every number is accepted up to its hard range and refused just past it with its pointer, the
// soft range (the editor's slider) lies inside the hard one, and what is written is read back.
#include <cmath>
#include <string>
#include <type_traits>

#include <gtest/gtest.h>
#include <glm/vec3.hpp>

#include "io/format_docs.h"
#include "io/forest_io.h"
#include "io/wind_field_table.h"
#include "species/validate_species.h"

namespace seedwood::core {
namespace {

/// A forest of one embedded species and one wind whose `key` is `json`; or the global wind's.
std::string forestWith(const std::string& key, const std::string& json, bool global) {
  const std::string wind = "{\"name\": \"w\"" + (global ? std::string() : ", \"" + key + "\": " + json) + "}";
  const std::string globalWind = global ? "{\"enabled\": true, \"" + key + "\": " + json + "}" : "{}";
  return "{\"format\": \"seedwood.forest\", \"version\": 1, \"species\": [{\"id\": \"s\", \"params\": {}}], "
         "\"trees\": [], \"winds\": [" + wind + "], \"globalWind\": " + globalWind + "}";
}

template <class T>
std::string valueJson(double v) {
  const std::string n = formatDouble(v);
  return std::is_same_v<T, glm::vec3> ? "[" + n + ", 0, 0]" : n;
}

template <class W, class Visit>
void checkTable(const W& defaults, bool global, Visit visit) {
  int fields = 0;
  visit(defaults, [&](const auto& field, const FieldInfo& info) {
    using T = std::remove_cvref_t<decltype(field)>;
    ++fields;
    const std::string key(info.key);
    const std::string pointer = (global ? "/globalWind/" : "/winds/0/") + key + (std::is_same_v<T, glm::vec3> ? "/0" : "");
    EXPECT_LE(info.min, info.uiMin) << key;
    EXPECT_LT(info.uiMin, info.uiMax) << key;
    EXPECT_LE(info.uiMax, info.max) << key;
    for (const double v : {info.min, info.max, info.uiMax}) {
      const Expected<ForestDesc> f = parseForest(forestWith(key, valueJson<T>(v), global), "f.json", std::string());
      ASSERT_TRUE(f) << key << " = " << v << ": " << formatErrors(f.errors());
      const Expected<ForestDesc> back = parseForest(writeForest(f.value()), "f.json", std::string());
      ASSERT_TRUE(back) << key;
      EXPECT_EQ(back.value(), f.value()) << key << ": written and read back";
    }
    const double over = info.max + std::max(1.0, std::abs(info.max) * 0.01);
    const Expected<ForestDesc> bad = parseForest(forestWith(key, valueJson<T>(over), global), "f.json", std::string());
    ASSERT_FALSE(bad) << key;
    EXPECT_EQ(formatErrors(bad.errors()), "f.json: " + pointer + ": must be in [" + formatDouble(info.min) + ", " +
                                              formatDouble(info.max) + "], got " + formatFloat(static_cast<float>(over)) + "\n");
  });
  EXPECT_GE(fields, 4);
}

TEST(WindFieldTable, TheLoaderAcceptsEachHardRangeAndRefusesPastItWithThePointer) {
  checkTable(WindPrimitive{}, false, [](auto& w, auto&& v) { visitWindFields(w, v); });
  checkTable(GlobalWind{}, true, [](auto& g, auto&& v) { visitGlobalWindFields(g, v); });
}

TEST(WindFieldTable, PulsationAndTurbulenceAcceptWhatTheLoaderAccepts) {
  // The editor's pulsation slider spans 0..20 rad/s, the loader 0..100: a typed 80 must load and stay.
  WindPrimitive w;
  visitWindFields(w, [](auto&, const FieldInfo& info) {
    if (info.key == "pulsation") {
      EXPECT_EQ(info.max, kMaxPulsation);
      EXPECT_EQ(info.uiMax, 20.0);
    }
    if (info.key == "turbulence") {
      EXPECT_EQ(info.max, kMaxTurbulence);
    }
  });
  const Expected<ForestDesc> f = parseForest(forestWith("pulsation", "80", false), "f.json", std::string());
  ASSERT_TRUE(f) << formatErrors(f.errors());
  EXPECT_EQ(f.value().winds[0].pulsation, 80.0f);
}

TEST(WindFieldTable, TheGeneratedReferenceListsEveryNumberWithItsSliderRange) {
  const std::string md = seedFormatMarkdown();
  const WindPrimitive wind;
  const GlobalWind global;
  visitWindFields(wind, [&](const auto&, const FieldInfo& info) {
    EXPECT_NE(md.find("`/winds/N/" + std::string(info.key) + "`"), std::string::npos) << info.key;
  });
  visitGlobalWindFields(global, [&](const auto&, const FieldInfo& info) {
    EXPECT_NE(md.find("`/globalWind/" + std::string(info.key) + "`"), std::string::npos) << info.key;
  });
  EXPECT_NE(md.find("[0, 100] (slider 0 to 20)"), std::string::npos) << "the pulsation row";
}

}  // namespace
}  // namespace seedwood::core
