// A YAML input file held together with where it came from and the command-line overrides
// applied to it, so that every diagnostic can point at file:line:column or at the --set that
// put a value there.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "base/error.h"

namespace stalk::config {

class Document {
 public:
  /// Reads and parses a file; malformed YAML or an unreadable file is an InputError.
  static Document load_file(const std::filesystem::path& path);
  /// The bytes of the file load_file reads, with its InputErrors (load_text of them, with the
  /// file's absolute folder, is load_file).
  static std::string read_file(const std::filesystem::path& path);
  /// Parses text already in memory (embedded defaults); `name` is used in messages.
  static Document load_text(const std::string& text, std::string name,
                            std::filesystem::path folder);
  /// A built-in file (base/embedded.h) by its path in the source tree, e.g.
  /// "loadcases/shear.yaml", named and placed under the embedded root; nothing if none.
  static std::optional<Document> load_embedded(const std::string& path);

  /// Applies "a.b.c=value" (list elements as `layers[1]` or `layers.1`). The value is parsed
  /// as YAML, so lists and maps may be given: --set 'nodes=[]'.
  void apply_override(const std::string& assignment);
  /// The same, but messages about the value name `shown_as` (the --set the user wrote, when
  /// `assignment` is what it was translated into).
  void apply_override(const std::string& assignment, const std::string& shown_as);

  const YAML::Node& root() const { return root_; }
  const std::string& name() const { return name_; }
  /// Folder of the file (where materials are looked up first).
  const std::filesystem::path& folder() const { return folder_; }

  /// Where the node at `key_path` came from: a --set, or file:line:column of `node`.
  base::SourceLocation locate(const std::string& key_path, const YAML::Node& node) const;

 private:
  YAML::Node root_;
  std::string name_;
  std::filesystem::path folder_;
  std::map<std::string, std::string> overrides_;  ///< key path -> the --set text
};

}  // namespace stalk::config
