// Atomic writes: content goes to a temporary file in the target's folder, which is renamed
// over the target only once it is complete, so a killed run never leaves a half-written file.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace stalk::io {

/// Writes `content` to `path` atomically. Throws std::runtime_error on failure.
void write_atomic(const std::filesystem::path& path, const std::string& content);

/// Writes several files as one: every content goes to its temporary name first, and only once
/// all are complete are they renamed over their targets, so a failure leaves every target as
/// it was (and no temporary file). Throws std::runtime_error on failure.
void write_atomic_all(const std::vector<std::pair<std::filesystem::path, std::string>>& files);

/// Calls `write(tmp)` to produce the file under a temporary name, then renames it to `path`.
/// `write` returns false on failure; the temporary file is then removed.
void write_atomic_with(const std::filesystem::path& path,
                       const std::function<bool(const std::filesystem::path&)>& write);

}  // namespace stalk::io
