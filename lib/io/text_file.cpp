#include "io/text_file.h"

#include <fstream>
#include <iterator>
#include <stdexcept>

namespace stalk::io {

std::string read_text_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!std::filesystem::is_regular_file(path) || !in)
    throw std::runtime_error(path.string() + ": expected a readable file");
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw std::runtime_error(path.string() + ": the file could not be read");
  return text;
}

}  // namespace stalk::io
