// Whole files read as bytes.
#pragma once

#include <filesystem>
#include <string>

namespace stalk::io {

/// The bytes of the file at `path`. Throws std::runtime_error, naming the path, when it is not
/// a readable regular file.
std::string read_text_file(const std::filesystem::path& path);

}  // namespace stalk::io
