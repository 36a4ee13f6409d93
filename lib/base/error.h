// Errors that reach the user. Input errors name where the bad value is (file:line:column),
// which key it belongs to, what was expected and what was found; the command line turns them
// into one diagnostic line and exit code 2 (bad input). Run failures use exit code 1.
#pragma once

#include <stdexcept>
#include <string>

namespace stalk::base {

inline constexpr int kExitOk = 0;
inline constexpr int kExitRunFailed = 1;
inline constexpr int kExitBadInput = 2;

/// Where a value came from. line and column are 1-based; 0 means "not known".
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;

  std::string str() const {
    if (line <= 0) return file;
    return file + ":" + std::to_string(line) + ":" + std::to_string(column);
  }
};

/// Bad input: a malformed file, an unknown key, a wrong unit, a value out of range, a
/// specimen that cannot be built. what() is the full one-line diagnostic.
class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, std::string key, std::string message)
      : std::runtime_error(format(where, key, message)),
        where_(std::move(where)),
        key_(std::move(key)),
        message_(std::move(message)) {}

  const SourceLocation& where() const { return where_; }
  const std::string& key() const { return key_; }
  const std::string& message() const { return message_; }

 private:
  static std::string format(const SourceLocation& where, const std::string& key,
                            const std::string& message) {
    std::string s = where.str();
    s += s.empty() ? "error: " : ": error: ";
    if (!key.empty()) s += "'" + key + "': ";
    return s + message;
  }

  SourceLocation where_;
  std::string key_;
  std::string message_;
};

/// A run that cannot go on: a diverging state (non-finite values, a particle moving more than
/// half its radius in one step), named by step, time and particle.
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace stalk::base
