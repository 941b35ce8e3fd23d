#pragma once
// Progress lines of the commands that run longer than a few seconds: one line each on stderr,
// flushed at once (so that a pipe or a log file sees them as they happen, not at exit), off with
// `--quiet`. Results stay on stdout.
#include <cstddef>
#include <functional>
#include <string>

namespace CLI {
class App;
}

namespace cbm::cli {

class Progress {
public:
  /// `-q,--quiet` on `cmd` (the lines then name it): no progress lines (warnings, errors still printed).
  void add_quiet_flag(CLI::App& cmd);
  bool quiet() const { return quiet_; }
  /// "cbm <command>: <text>" on stderr, flushed; nothing when quiet.
  void line(const std::string& text) const;
  /// BladeAnalysisOptions::on_station for the sections of a blade: a line at most every 2 s and at the
  /// last section (empty when quiet).
  std::function<void(std::size_t, std::size_t, double)> sections() const;

private:
  std::string command_;
  bool quiet_ = false;
};

}  // namespace cbm::cli
