#include "config/schema.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include <fmt/format.h>

namespace stalk::config {
namespace {

std::string number_text(double v, const base::Dimension& d) {
  std::string s = fmt::format("{:g}", v);
  if (!d.is_none()) s += " " + base::si_symbol(d);
  return s;
}

std::string kind_word(const Key& k) {
  switch (k.kind) {
    case Kind::number:
      return k.dimension.is_none() ? "number" : dimension_word(k.dimension);
    case Kind::integer:
      return "integer";
    case Kind::boolean:
      return "true or false";
    case Kind::text:
      return "text";
    case Kind::choice:
      return "one of";
    case Kind::map:
      return "map";
    case Kind::list:
      return k.element_kind == Kind::text ? "list of text" : "list of maps";
    case Kind::vector:
      return "vector of 3: " +
             (k.dimension.is_none() ? std::string("numbers") : dimension_word(k.dimension));
  }
  return "";
}

}  // namespace

std::string dimension_word(const base::Dimension& d) {
  using namespace base;
  if (d == dim::none) return "dimensionless number";
  if (d == dim::length) return "length";
  if (d == dim::mass) return "mass";
  if (d == dim::time) return "time";
  if (d == dim::angle) return "angle";
  if (d == dim::velocity) return "velocity";
  if (d == dim::acceleration) return "acceleration";
  if (d == dim::angular_velocity) return "angular velocity";
  if (d == dim::force) return "force";
  if (d == dim::pressure) return "pressure";
  if (d == dim::density) return "density";
  if (d == dim::stiffness_per_area) return "stiffness per area";
  return "quantity in " + si_symbol(d);
}

std::string Key::range_text() const {
  const bool lo = min > -std::numeric_limits<double>::infinity();
  const bool hi = max < std::numeric_limits<double>::infinity();
  const base::Dimension d =
      kind == Kind::number || kind == Kind::vector ? dimension : base::Dimension{};
  if (lo && hi)
    return fmt::format("{}{:g}, {:g}{}{}", min_open ? "(" : "[", min, max, max_open ? ")" : "]",
                       d.is_none() ? "" : " " + base::si_symbol(d));
  if (lo) return fmt::format("{} {}", min_open ? ">" : ">=", number_text(min, d));
  if (hi) return fmt::format("{} {}", max_open ? "<" : "<=", number_text(max, d));
  return "";
}

std::string Key::expected() const {
  switch (kind) {
    case Kind::number: {
      std::string s = dimension.is_none()
                          ? "a number"
                          : fmt::format(
                                "a {} (a number in {} or text with a "
                                "unit)",
                                dimension_word(dimension), base::si_symbol(dimension));
      const std::string r = range_text();
      if (!r.empty()) s += (r[0] == '[' || r[0] == '(' ? " in " : " ") + r;
      return s;
    }
    case Kind::integer: {
      const std::string r = range_text();
      if (r.empty()) return "an integer";
      return (r[0] == '[' || r[0] == '(' ? "an integer in " : "an integer ") + r;
    }
    case Kind::boolean:
      return "true or false";
    case Kind::text:
      return "text";
    case Kind::choice: {
      std::string s = "one of ";
      for (std::size_t k = 0; k < choices.size(); ++k)
        s += (k ? ", " : "") + choices[k];
      return s;
    }
    case Kind::map:
      return "a map of keys";
    case Kind::list:
      return element_kind == Kind::text ? "a list of text" : "a list of maps";
    case Kind::vector:
      return dimension.is_none()
                 ? std::string("a list of 3 numbers")
                 : fmt::format("a list of 3 components of {} (numbers in {} or text with a unit)",
                               dimension_word(dimension), base::si_symbol(dimension));
  }
  return "";
}

Key& Schema::add(std::string name, Kind kind) {
  Key k;
  k.name = std::move(name);
  k.kind = kind;
  keys_.push_back(std::move(k));
  return keys_.back();
}

Key& Schema::number(std::string name, base::Dimension dimension) {
  Key& k = add(std::move(name), Kind::number);
  k.dimension = dimension;
  return k;
}
Key& Schema::vector(std::string name, base::Dimension dimension) {
  Key& k = add(std::move(name), Kind::vector);
  k.dimension = dimension;
  return k;
}
Key& Schema::integer(std::string name) {
  return add(std::move(name), Kind::integer);
}
Key& Schema::boolean(std::string name) {
  return add(std::move(name), Kind::boolean);
}
Key& Schema::text(std::string name) {
  return add(std::move(name), Kind::text);
}
Key& Schema::choice(std::string name, std::vector<std::string> choices) {
  Key& k = add(std::move(name), Kind::choice);
  k.choices = std::move(choices);
  return k;
}
Key& Schema::map(std::string name, const Schema& schema) {
  Key& k = add(std::move(name), Kind::map);
  k.element = &schema;
  return k;
}
Key& Schema::list(std::string name, const Schema& element_schema) {
  Key& k = add(std::move(name), Kind::list);
  k.element = &element_schema;
  return k;
}
Key& Schema::text_list(std::string name) {
  Key& k = add(std::move(name), Kind::list);
  k.element_kind = Kind::text;
  return k;
}

const Key* Schema::find(std::string_view key) const {
  for (const auto& k : keys_)
    if (k.name == key) return &k;
  return nullptr;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string Schema::nearest(std::string_view key) const {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, key.size() / 3) + 1;
  for (const auto& k : keys_) {
    const std::size_t d = edit_distance(key, k.name);
    if (d < best_distance) best_distance = d, best = k.name;
  }
  return best;
}

std::string Schema::key_list() const {
  std::set<std::string> names;
  for (const auto& k : keys_)
    names.insert(k.name);
  std::string s;
  for (const auto& n : names)
    s += (s.empty() ? "" : ", ") + n;
  return s;
}

namespace {

std::string escape_cell(std::string text) {
  for (std::size_t k = text.find('|'); k != std::string::npos; k = text.find('|', k + 2))
    text.replace(k, 1, "\\|");
  return text;
}

}  // namespace

std::string markdown_reference(const Schema& root, const std::string& title) {
  std::ostringstream out;
  out << "## " << title << "\n";
  std::vector<std::pair<const Schema*, std::string>> todo{{&root, root.name()}};
  std::set<const Schema*> done;
  while (!todo.empty()) {
    auto [schema, path] = todo.front();
    todo.erase(todo.begin());
    if (!done.insert(schema).second) continue;
    out << "\n### `" << path << "`\n\n" << schema->doc() << "\n\n";
    out << "| key | type | default | range | description |\n|---|---|---|---|---|\n";
    for (const Key& k : schema->keys()) {
      std::string type = kind_word(k);
      if (k.kind == Kind::number && !k.dimension.is_none())
        type += " (" + base::si_symbol(k.dimension) + ")";
      if (k.kind == Kind::choice) type += " " + k.expected().substr(7);
      if (k.is_sourced) type += ", sourced";
      std::string def =
          k.default_text ? "`" + *k.default_text + "`" : (k.is_required ? "required" : "—");
      std::string desc = k.description;
      if (k.element != nullptr) {
        const std::string child = path + "." + k.name + (k.kind == Kind::list ? "[]" : "");
        desc += " See `" + child + "`.";
        todo.emplace_back(k.element, child);
      }
      out << "| `" << k.name << "` | " << type << " | " << def << " | " << k.range_text() << " | "
          << escape_cell(desc) << " |\n";
    }
  }
  return out.str();
}

}  // namespace stalk::config
