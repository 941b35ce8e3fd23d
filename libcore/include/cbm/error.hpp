#pragma once
// Project exceptions. Every message is one line naming the source (file), the item and the problem,
// so the CLI can print it as it is.
#include <stdexcept>
#include <string>

namespace cbm {

/// Bad input or misuse: a file that cannot be read, a missing key, an invalid value.
class InputError : public std::runtime_error {
 public:
  /// The message "source: item: problem" (an empty source or item is left out with its ": ").
  InputError(const std::string& source, const std::string& item, const std::string& problem)
      : std::runtime_error(compose(source, item, problem)) {}
  /// A message composed by the caller, used as it is (it should name the source and the item itself).
  explicit InputError(const std::string& message) : std::runtime_error(message) {}

 private:
  /// "source: item: problem", each of source and item left out with its ": " when empty.
  static std::string compose(const std::string& source, const std::string& item, const std::string& problem) {
    std::string s;
    if (!source.empty()) s += source + ": ";
    if (!item.empty()) s += item + ": ";
    return s + problem;
  }
};

/// A numerical outcome that prevents a result: singular system, no convergence.
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace cbm
