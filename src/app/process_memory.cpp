#include "app/process_memory.hpp"

#include <fstream>
#include <sstream>
#include <string>

namespace clod {

std::uint64_t peak_resident_bytes() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) != 0) continue;
    std::istringstream fields(line.substr(6));
    std::uint64_t kilobytes = 0;
    fields >> kilobytes;  // "VmHWM:    140464 kB"
    return kilobytes * 1024;
  }
  return 0;
}

}  // namespace clod
