#include "hskel/core/peak_memory.h"

#include <fstream>
#include <string>

namespace hskel {

double peak_memory_mb() {
  std::ifstream in("/proc/self/status");
  std::string key;
  while (in >> key) {
    if (key == "VmHWM:") {
      double kb = 0;
      in >> kb;
      return kb / 1024.0;
    }
    std::getline(in, key);
  }
  return 0.0;
}

bool reset_peak_memory() {
  // "5" resets the peak RSS (Documentation/filesystems/proc.rst, since Linux 4.0).
  std::ofstream out("/proc/self/clear_refs");
  if (!out) return false;
  out << "5";
  out.flush();
  return static_cast<bool>(out);
}

}  // namespace hskel
