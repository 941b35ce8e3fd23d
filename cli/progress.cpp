#include "progress.hpp"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <condition_variable>
#include <iostream>
#include <mutex>
#include <thread>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

namespace cbm::cli {
namespace {

using Clock = std::chrono::steady_clock;
// A run shorter than this says nothing; after it, a changed stage is printed at most every kEvery,
// an unchanged one every kStill (a line that says the run is alive).
// CBM_PROGRESS_AFTER_S in the environment moves it (the tests: 0 to see the lines of a short run, a
// large value to keep the stderr of runs slowed by sanitizers to its warnings and errors).
constexpr double kQuietForDefault = 3.0;  // [s]
constexpr auto kEvery = std::chrono::seconds(2);
constexpr auto kStill = std::chrono::seconds(15);
constexpr auto kTick = std::chrono::milliseconds(250);

}  // namespace

struct Progress::State {
  bool quiet = false;
  std::string command;
  std::mutex m;
  std::condition_variable cv;
  std::string text;
  bool changed = false, stop = false;
  Clock::time_point t0 = Clock::now(), printed{};
  std::chrono::duration<double> quiet_for{kQuietForDefault};
  std::thread ticker;

  void print_locked(Clock::time_point now) {
    std::cerr << fmt::format("cbm {}: {} ({:.0f} s)", command, text, std::chrono::duration<double>(now - t0).count())
              << std::endl;  // endl: flushed, a pipe sees it now
    printed = now;
    changed = false;
  }
  void run() {
    std::unique_lock<std::mutex> lock(m);
    while (!stop) {
      cv.wait_for(lock, kTick);
      if (stop) break;
      const auto now = Clock::now();
      if (text.empty() || now - t0 < quiet_for) continue;
      if ((changed && now - printed >= kEvery) || now - printed >= kStill) print_locked(now);
    }
  }
};

Progress::Run::~Run() {
  if (!s_ || !s_->ticker.joinable()) return;
  {
    const std::lock_guard<std::mutex> lock(s_->m);
    s_->stop = true;
  }
  s_->cv.notify_all();
  s_->ticker.join();
}

Progress::Progress() : s_(std::make_shared<State>()) {}

void Progress::add_quiet_flag(CLI::App& cmd) {
  s_->command = cmd.get_name();
  cmd.add_flag("-q,--quiet", s_->quiet, "no progress lines on stderr (warnings and errors are still printed)");
}

bool Progress::quiet() const { return s_->quiet; }

Progress::Run Progress::start() const {
  if (s_->quiet) return Run(nullptr);
  s_->t0 = Clock::now();
  if (const char* e = std::getenv("CBM_PROGRESS_AFTER_S")) {
    char* end = nullptr;
    const double v = std::strtod(e, &end);
    if (end != e && *end == '\0' && v >= 0.0 && std::isfinite(v)) s_->quiet_for = std::chrono::duration<double>(v);
  }
  s_->stop = false;
  s_->ticker = std::thread([s = s_] { s->run(); });
  return Run(s_);
}

void Progress::stage(const std::string& text) const {
  const std::lock_guard<std::mutex> lock(s_->m);
  if (text != s_->text) s_->text = text, s_->changed = true;
}

std::function<void(std::size_t, std::size_t, double)> Progress::sections() const {
  if (s_->quiet) return {};
  return [s = s_](std::size_t done, std::size_t total, double r) {
    const std::lock_guard<std::mutex> lock(s->m);
    s->text = fmt::format("sections: {}/{} meshed and solved (last r/R {:g})", done, total, r);
    s->changed = true;
  };
}

}  // namespace cbm::cli
