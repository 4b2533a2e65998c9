// libFuzzer target: the editor's recovery files (editor/app/autosave.h: what autosave writes and the next
// start offers back). Any bytes give a recovery or errors naming the file, never a crash, hang, throw or
// sanitizer report. No other file is read (parseRecovery without the saved state). Built and run by tools/fuzz.
#include <string_view>

#include "app/autosave.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto r = seedwood::editor::parseRecovery(text, "fuzz.recovery.json", false);
  if (!r && r.errors().empty()) __builtin_trap();  // a failure without an error
  return 0;
}
