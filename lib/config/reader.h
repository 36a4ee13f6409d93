// Typed access to one YAML map through its declared Schema.
//
// Constructing a Reader validates the whole map and everything below it against the schema:
// unknown keys (with the nearest valid key suggested), duplicate keys, wrong types, wrong
// units, values out of range and missing required keys are InputErrors naming file:line:column
// and the key path. Afterwards the getters only convert: numbers come back in SI, defaults are
// applied, and asking for an undeclared key is a programming error (std::logic_error).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "base/vec3.h"
#include "config/document.h"
#include "config/schema.h"

namespace stalk::config {

class Reader {
 public:
  /// Validates `doc`'s root map against `schema`.
  Reader(const Document& doc, const Schema& schema);

  bool has(std::string_view key) const;  ///< present in the file (defaults do not count)
  double number(std::string_view key) const;
  std::optional<double> maybe_number(std::string_view key) const;
  base::Vec3 vector(std::string_view key) const;
  long integer(std::string_view key) const;
  bool boolean(std::string_view key) const;
  std::string text(std::string_view key) const;
  std::optional<std::string> maybe_text(std::string_view key) const;
  std::vector<std::string> text_list(std::string_view key) const;
  /// The source text of a sourced key ("" when the key is absent and has a default).
  std::string source(std::string_view key) const;
  /// A nested map; an absent one reads as empty, so its defaults apply.
  Reader map(std::string_view key) const;
  std::vector<Reader> list(std::string_view key) const;

  /// Key path of this map ("" for the root), and of a key inside it.
  const std::string& path() const { return path_; }
  std::string path_of(std::string_view key) const;
  base::SourceLocation location() const;
  base::SourceLocation location_of(std::string_view key) const;
  /// Throws an InputError at `key` (or at this map when `key` is empty).
  [[noreturn]] void fail(std::string_view key, const std::string& message) const;

 private:
  /// A child reader over a map that its root reader has already validated.
  Reader(const Document* doc, const Schema* schema, const YAML::Node& node, std::string path,
         base::SourceLocation where);
  void validate() const;
  const Key& declared(std::string_view key) const;
  YAML::Node value_node(std::string_view key) const;  ///< the value (unwrapped if sourced)
  YAML::Node effective(std::string_view key) const;   ///< value node or parsed default

  const Document* doc_;
  const Schema* schema_;
  YAML::Node node_;
  std::string path_;
  base::SourceLocation where_;  ///< the key that holds this map (or the map itself)
};

}  // namespace stalk::config
