#include "io/atomic_file.h"

#include <fstream>
#include <stdexcept>

#include <unistd.h>

namespace stalk::io {
namespace {

std::filesystem::path temporary(const std::filesystem::path& path) {
  std::filesystem::path tmp = path;
  tmp += ".tmp" + std::to_string(::getpid());
  return tmp;
}

bool write_file(const std::filesystem::path& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary);
  out << content;
  out.close();
  return static_cast<bool>(out);
}

}  // namespace

void write_atomic_with(const std::filesystem::path& path,
                       const std::function<bool(const std::filesystem::path&)>& write) {
  const std::filesystem::path tmp = temporary(path);
  if (!write(tmp)) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw std::runtime_error("cannot write " + path.string());
  }
  std::filesystem::rename(tmp, path);
}

void write_atomic(const std::filesystem::path& path, const std::string& content) {
  write_atomic_with(path,
                    [&](const std::filesystem::path& tmp) { return write_file(tmp, content); });
}

void write_atomic_all(const std::vector<std::pair<std::filesystem::path, std::string>>& files) {
  for (std::size_t k = 0; k < files.size(); ++k)
    if (!write_file(temporary(files[k].first), files[k].second)) {
      std::error_code ignored;
      for (std::size_t m = 0; m <= k; ++m)
        std::filesystem::remove(temporary(files[m].first), ignored);
      throw std::runtime_error("cannot write " + files[k].first.string());
    }
  for (const auto& [path, content] : files)
    std::filesystem::rename(temporary(path), path);
}

}  // namespace stalk::io
