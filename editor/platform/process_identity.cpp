#include "platform/process_identity.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <sstream>

namespace seedwood::editor {

uint64_t processStartTime(int64_t pid) {
  if (pid <= 0) return 0;
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat;
  if (!std::getline(in, stat)) return 0;
  // "pid (comm) state ppid ...": comm may hold spaces and parentheses, so count fields after the last ')'.
  const size_t close = stat.rfind(')');
  if (close == std::string::npos) return 0;
  std::istringstream rest(stat.substr(close + 1));
  std::string field;
  for (int i = 3; i <= 22 && (rest >> field); ++i) {
    if (i == 22) {
      try {
        return std::stoull(field);
      } catch (...) {
        return 0;
      }
    }
  }
  return 0;
}

ProcessIdentity currentProcess() {
  ProcessIdentity p;
  p.pid = static_cast<int64_t>(getpid());
  p.startTime = processStartTime(p.pid);
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) == 0) p.host = host;
  return p;
}

bool processAlive(const ProcessIdentity& owner) {
  if (owner.pid <= 0 || owner.pid > INT32_MAX) return false;
  const ProcessIdentity self = currentProcess();
  if (!owner.host.empty() && !self.host.empty() && owner.host != self.host) return true;
  if (kill(static_cast<pid_t>(owner.pid), 0) != 0 && errno != EPERM) return false;  // no such process
  if (owner.startTime == 0) return true;
  const uint64_t now = processStartTime(owner.pid);
  return now == 0 || now == owner.startTime;  // another start time: the pid was reused, the owner is gone
}

}  // namespace seedwood::editor
