// Peak resident memory of this process, for the benchmarks (issue 4 "peak memory"). Linux only: reads
// /proc/self/status (VmHWM) and resets the high-water mark through /proc/self/clear_refs; elsewhere the
// functions return 0 / false.
#pragma once

namespace hskel {

// Peak resident set size of this process since start or since the last successful reset, in MiB.
double peak_memory_mb();

// Current resident set size of this process, in MiB.
double resident_memory_mb();

// Resets the peak to the current resident size so that the next peak_memory_mb() measures what follows.
// Returns false when the system does not allow it (then peak_memory_mb() keeps the process-wide peak).
bool reset_peak_memory();

}  // namespace hskel
