#pragma once
// Output files with the toolkit's error convention: a file that cannot be opened or written is an
// InputError naming it (item "output"), never a silently empty result.
#include <filesystem>
#include <fstream>
#include <string>

namespace cbm {

/// `path` opened for writing; InputError(path, "output", "cannot be written") when it cannot be.
std::ofstream open_output(const std::filesystem::path& path);

/// Flushes a stream from open_output; InputError(path, "output", "write failed") when a write failed
/// (a full disk), so that a truncated file is never reported as written.
void close_output(std::ofstream& f, const std::filesystem::path& path);

/// Writes `text` to `path`; InputError when the file cannot be opened or the write fails.
void write_text_file(const std::filesystem::path& path, const std::string& text);

}  // namespace cbm
