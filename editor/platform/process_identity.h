#pragma once
/// Which process owns a file: its pid, its start time (so a reused pid is not taken for the owner) and the
/// host name (a recovery folder on a shared home may be seen from two machines). Linux: /proc; elsewhere the
/// start time is 0 and only the pid is compared.
#include <cstdint>
#include <string>

namespace seedwood::editor {

struct ProcessIdentity {
  int64_t pid = 0;          ///< 0 = unknown
  uint64_t startTime = 0;   ///< clock ticks after boot (/proc/PID/stat field 22); 0 = unknown
  std::string host;         ///< gethostname(); "" = unknown
};

/// This process.
[[nodiscard]] ProcessIdentity currentProcess();
/// The start time of process `pid`, 0 when it does not exist or /proc does not say.
[[nodiscard]] uint64_t processStartTime(int64_t pid);
/// Whether the process `owner` still runs: on this host, the pid exists and (when both are known) started
/// at the same time. A process on another host is taken as alive (it cannot be checked from here).
[[nodiscard]] bool processAlive(const ProcessIdentity& owner);

}  // namespace seedwood::editor
