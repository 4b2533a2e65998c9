// libFuzzer target: editor scripts (`seedwood edit --script`, docs/scripting.md). Any text gives a list
// of steps or errors, never a crash, hang or sanitizer report; a failure always says why, and parsing
// the same text again gives the same steps. Built and run by tools/fuzz.
#include <string_view>

#include "app/script/script.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto steps = seedwood::editor::parseScript(text, "fuzz.json");
  if (!steps) {
    if (steps.errors().empty()) __builtin_trap();  // a failure without an error
    return 0;
  }
  const auto again = seedwood::editor::parseScript(text, "fuzz.json");
  if (!again || again.value().size() != steps.value().size()) __builtin_trap();
  for (size_t i = 0; i < steps.value().size(); ++i) {
    if (again.value()[i].kind != steps.value()[i].kind || again.value()[i].source != steps.value()[i].source) __builtin_trap();
  }
  return 0;
}
