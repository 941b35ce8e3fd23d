#include "progress.hpp"

#include <chrono>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

namespace cbm::cli {

void Progress::add_quiet_flag(CLI::App& cmd) {
  command_ = cmd.get_name();
  cmd.add_flag("-q,--quiet", quiet_, "no progress lines on stderr (warnings and errors are still printed)");
}

void Progress::line(const std::string& text) const {
  if (quiet_) return;
  std::cerr << "cbm " << command_ << ": " << text << std::endl;  // endl: flushed when piped too
}

std::function<void(std::size_t, std::size_t, double)> Progress::sections() const {
  if (quiet_) return {};
  using Clock = std::chrono::steady_clock;
  constexpr auto kEvery = std::chrono::seconds(2);  // a line per section would flood a 60-station blade
  auto state = std::make_shared<std::pair<Clock::time_point, Clock::time_point>>(Clock::now(), Clock::now());
  return [this, state, kEvery](std::size_t done, std::size_t total, double r) {
    const auto now = Clock::now();
    if (done < total && now - state->second < kEvery) return;
    state->second = now;
    line(fmt::format("sections {}/{} solved (last r/R {:g}), {:.1f} s", done, total, r,
                     std::chrono::duration<double>(now - state->first).count()));
  };
}

}  // namespace cbm::cli
