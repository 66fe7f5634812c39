#include "hskel/core/peak_memory.h"

#include <fstream>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <string>

namespace hskel {

namespace {

double status_field_mb(const std::string& field) {
  std::ifstream in("/proc/self/status");
  std::string key;
  while (in >> key) {
    if (key == field) {
      double kb = 0;
      in >> kb;
      return kb / 1024.0;
    }
    std::getline(in, key);
  }
  return 0.0;
}

}  // namespace

double peak_memory_mb() { return status_field_mb("VmHWM:"); }

double resident_memory_mb() { return status_field_mb("VmRSS:"); }

bool reset_peak_memory() {
#ifdef __GLIBC__
  // Return the heap's free pages to the system first, so that the resident size the peak restarts from is the
  // live data (glibc keeps freed memory resident, which would hide the next run's own peak).
  malloc_trim(0);
#endif
  // "5" resets the peak RSS (Documentation/filesystems/proc.rst, since Linux 4.0).
  std::ofstream out("/proc/self/clear_refs");
  if (!out) return false;
  out << "5";
  out.flush();
  return static_cast<bool>(out);
}

}  // namespace hskel
