// Output files (cbm/output_file.hpp).
#include "cbm/output_file.hpp"

#include "cbm/error.hpp"

namespace cbm {

std::ofstream open_output(const std::filesystem::path& path) {
  std::ofstream f(path);
  if (!f) throw InputError(path.string(), "output", "cannot be written");
  return f;
}

void close_output(std::ofstream& f, const std::filesystem::path& path) {
  f.flush();
  if (!f) throw InputError(path.string(), "output", "write failed");
  f.close();
}

void write_text_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream f = open_output(path);
  f << text;
  close_output(f, path);
}

}  // namespace cbm
