// SHA-256 (FIPS 180-4) of a byte string, as 64 lowercase hex digits: the seal of a blind
// test's labels (lib/diagnose/blind.h), written before the diagnosis runs.
#pragma once

#include <string>
#include <string_view>

namespace stalk::base {

std::string sha256_hex(std::string_view bytes);

}  // namespace stalk::base
