#pragma once
// SHA-256 (FIPS 180-4) of a byte string, as 64 lowercase hex digits: identifies a study and its
// baseline inputs in the sample database.
#include <string>
#include <string_view>

namespace cbm::mc {

/// The SHA-256 digest of `data` as 64 lowercase hex digits.
std::string sha256_hex(std::string_view data);

}  // namespace cbm::mc
