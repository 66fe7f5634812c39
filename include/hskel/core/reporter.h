// Progress and log reporting. The library never prints: long operations take a `const Reporter&` and send
// their log lines and progress through its callbacks; the CLI renders them (spdlog), tests may capture them.
// A default-constructed Reporter discards everything.
#pragma once

#include <functional>
#include <string>
#include <utility>

namespace hskel {

enum class LogLevel { debug, info, warning };

struct Reporter {
  // Called with a log line (no trailing newline).
  std::function<void(LogLevel, const std::string&)> on_log;
  // Called with a stage name and its completed fraction in [0, 1].
  std::function<void(const std::string& stage, double fraction)> on_progress;

  void log(LogLevel level, const std::string& message) const {
    if (on_log) on_log(level, message);
  }
  void debug(const std::string& m) const { log(LogLevel::debug, m); }
  void info(const std::string& m) const { log(LogLevel::info, m); }
  void warn(const std::string& m) const { log(LogLevel::warning, m); }
  void progress(const std::string& stage, double fraction) const {
    if (on_progress) on_progress(stage, fraction);
  }
};

// A reporter that discards everything, for default arguments.
inline const Reporter& silent_reporter() {
  static const Reporter r;
  return r;
}

}  // namespace hskel
