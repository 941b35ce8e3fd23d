#pragma once
// The benchmarks' main: an error (a file that cannot be read, a bad argument) ends the run with one line
// on stderr naming the benchmark and exit status 2, as the CLI's errors do, instead of std::terminate.
#include <cstdio>
#include <exception>
#include <filesystem>

namespace cbm::bench {

template <class Body>
int guarded(const char* argv0, Body&& body) {
  try {
    return body();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", std::filesystem::path(argv0).filename().c_str(), e.what());
    return 2;
  }
}

}  // namespace cbm::bench
