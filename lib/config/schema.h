// Declared input schemas. Every key a YAML file may hold is declared once, with its type, its
// physical dimension, its range, its default and a doc string; the validator, the getters of
// config::Reader and the generated format reference (docs/specimen-format.md) all read these
// declarations, so the docs cannot drift from what the code accepts.
//
//   Schema outline("outline", "Shape of the cross-section.");
//   outline.choice("shape", {"circle", "ellipse"}).fallback("circle").doc("...");
//   outline.number("diameter", base::dim::length).above(0).doc("Outer diameter D.");
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "base/units.h"

namespace stalk::config {

class Schema;

enum class Kind { number, integer, boolean, text, choice, map, list, vector };

/// One declared key. Built fluently through Schema's adders.
struct Key {
  std::string name;
  Kind kind = Kind::number;
  base::Dimension dimension;  ///< numbers and vectors: the physical dimension of the value
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;                    ///< true: value must be > min (else >= min)
  bool max_open = false;                    ///< true: value must be < max (else <= max)
  std::optional<std::string> default_text;  ///< YAML text of the default; none: no default
  bool is_required = false;
  bool is_sourced = false;  ///< value written as {value: ..., source: "..."}
  std::vector<std::string> choices;
  std::string description;
  const Schema* element = nullptr;  ///< map: its schema; list: schema of its maps
  Kind element_kind = Kind::map;    ///< list: kind of its elements (map or text)

  Key& above(double v) { return min = v, min_open = true, *this; }
  Key& at_least(double v) { return min = v, min_open = false, *this; }
  Key& below(double v) { return max = v, max_open = true, *this; }
  Key& at_most(double v) { return max = v, max_open = false, *this; }
  Key& fallback(std::string yaml_text) { return default_text = std::move(yaml_text), *this; }
  Key& required() { return is_required = true, *this; }
  Key& sourced() { return is_sourced = true, *this; }
  Key& doc(std::string text) { return description = std::move(text), *this; }

  /// "a length > 0 m", "an integer >= 1", "one of circle, ellipse", ...
  std::string expected() const;
  /// "> 0 m", "[0, 0.5)", "" for no range.
  std::string range_text() const;
};

/// A named set of keys (one YAML map). Schemas refer to each other by pointer and must
/// outlive their readers; the built-in schemas are function-local statics.
class Schema {
 public:
  Schema(std::string name, std::string doc) : name_(std::move(name)), doc_(std::move(doc)) {}
  Schema(const Schema&) = delete;
  Schema& operator=(const Schema&) = delete;

  Key& number(std::string name, base::Dimension dimension);
  /// Three components, each a number in SI or text with a unit: [0, 0, -9.81 m/s^2].
  Key& vector(std::string name, base::Dimension dimension);
  Key& integer(std::string name);
  Key& boolean(std::string name);
  Key& text(std::string name);
  Key& choice(std::string name, std::vector<std::string> choices);
  Key& map(std::string name, const Schema& schema);
  Key& list(std::string name, const Schema& element_schema);
  Key& text_list(std::string name);

  const std::string& name() const { return name_; }
  const std::string& doc() const { return doc_; }
  const std::vector<Key>& keys() const { return keys_; }
  const Key* find(std::string_view key) const;
  /// The declared key closest to a misspelt one, or "" when none is close.
  std::string nearest(std::string_view key) const;
  /// Sorted declared key names, comma separated (for messages and `stalk explain`).
  std::string key_list() const;

 private:
  Key& add(std::string name, Kind kind);

  std::string name_;
  std::string doc_;
  std::vector<Key> keys_;
};

/// Edit distance (Levenshtein) between two key names.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// Human word for a dimension: "length", "pressure", "dimensionless number", ...
std::string dimension_word(const base::Dimension& d);

/// The Markdown reference of a schema and of every schema below it, in declaration order:
/// a `##` heading with `title`, then a `###` table per schema.
std::string markdown_reference(const Schema& root, const std::string& title);

}  // namespace stalk::config
