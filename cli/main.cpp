// cbm: command-line front end of the composite blade toolkit.
#include <exception>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "cbm/core/threads.hpp"
#include "cbm/cbm/version.hpp"
#include "commands.hpp"

#if defined(__linux__) && defined(__GLIBC__)
#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#endif

namespace {

// First touch of fresh memory is what makes a single solve slow in a new process: the 25,600-element
// tube takes 12,600 page faults (4 kB each) in its first solve, 0.18 s of its 0.42 s of CPU time on
// this virtual machine, and none when the memory is reused. With keep_freed_memory every block comes
// from the brk heap and freed memory stays in it; so the heap is grown once by a block that is marked
// for transparent huge pages (where the kernel's policy is `madvise`) and then freed: later
// allocations are carved out of it and fault in 2 MB at a time (about 200 faults). Only address space
// is reserved; pages are still allocated on first touch. Skipped under AddressSanitizer, which has
// its own allocator. (glibc's tunable glibc.malloc.hugetlb=1 does the same, but only from the
// environment at program start.)
void reserve_huge_page_heap() {
#if defined(__linux__) && defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
  constexpr std::size_t kReserve = std::size_t(256) << 20;  // [bytes]; more than a 50,000-element solve
  constexpr std::uintptr_t kHuge = std::uintptr_t(2) << 20;
  void* p = std::malloc(kReserve);
  if (!p) return;
  const auto a = reinterpret_cast<std::uintptr_t>(p);
  const std::uintptr_t lo = (a + kHuge - 1) & ~(kHuge - 1), hi = (a + kReserve) & ~(kHuge - 1);
  if (hi > lo) madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);  // advice only: failure is harmless
  std::free(p);
#endif
}

}  // namespace

int main(int argc, char** argv) {
  // Parallelism is across sections (--jobs); BLAS threads inside each solve would oversubscribe.
  cbm::use_single_threaded_blas();
  // Blades and rotors solve many sections: reuse freed memory instead of touching fresh pages.
  if (cbm::keep_freed_memory()) reserve_huge_page_heap();
  CLI::App app{"cbm - composite rotor-blade cross-sections, beam properties and blade dynamics"};
  app.set_version_flag("--version", cbm::version());
  app.require_subcommand(1);
  // One line on failure, as every other error (CLI11's default adds "Run with --help ...").
  app.failure_message([](const CLI::App*, const CLI::Error& e) { return std::string("cbm: error: ") + e.what() + "\n"; });
  cbm::cli::add_solve(app);
  cbm::cli::add_fanplot(app);
  cbm::cli::add_modes(app);
  cbm::cli::add_section(app);
  cbm::cli::add_blade(app);
  cbm::cli::add_hover(app);
  cbm::cli::add_flight(app);
  cbm::cli::add_manoeuvre(app);
  cbm::cli::add_mc(app);
  cbm::cli::add_vibration(app);
  cbm::cli::add_airfoil(app);
  // A word that is no command would reach CLI11 as a stray positional ("A subcommand is required").
  if (argc > 1 && argv[1][0] != '-') {
    std::string names;
    bool known = false;
    for (const CLI::App* c : app.get_subcommands({})) {
      names += (names.empty() ? "" : ", ") + c->get_name();
      known = known || c->get_name() == argv[1];
    }
    if (!known) {
      std::cerr << "cbm: error: '" << argv[1] << "' is not a command (commands: " << names << "; cbm --help)\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "cbm: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
