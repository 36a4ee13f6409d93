#include "config/reader.h"

#include <cmath>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

namespace stalk::config {
namespace {

std::string join_path(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

std::string shown(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a map";
  return "nothing";
}

bool in_range(const Key& k, double v) {
  if (k.min_open ? !(v > k.min) : !(v >= k.min)) return false;
  if (k.max_open ? !(v < k.max) : !(v <= k.max)) return false;
  return true;
}

// Converts a scalar to SI for a number key; returns an error text or "".
std::string to_number(const Key& k, const YAML::Node& node, double& value) {
  if (!node.IsScalar()) return "expected " + k.expected() + ", found " + shown(node);
  const std::string& text = node.Scalar();
  if (base::parse_number(text, value)) return "";
  base::Quantity q;
  try {
    q = base::parse_quantity(text);
  } catch (const std::invalid_argument& e) {
    return "expected " + k.expected() + ", found '" + text + "' (" + e.what() + ")";
  }
  if (!(q.dimension == k.dimension))
    return fmt::format("expected {}, found '{}', which is a {}", k.expected(), text,
                       dimension_word(q.dimension));
  value = q.value;
  return "";
}

std::string to_integer(const Key& k, const YAML::Node& node, long& value) {
  double v = 0;
  if (!node.IsScalar() || !base::parse_number(node.Scalar(), v) || v != std::floor(v) ||
      std::abs(v) > 9.007e15)
    return "expected " + k.expected() + ", found " + shown(node);
  value = static_cast<long>(v);
  return "";
}

}  // namespace

Reader::Reader(const Document& doc, const Schema& schema)
    : Reader(&doc, &schema, doc.root(), "", doc.locate("", doc.root())) {
  validate();
}

Reader::Reader(const Document* doc, const Schema* schema, const YAML::Node& node, std::string path,
               base::SourceLocation where)
    : doc_(doc), schema_(schema), node_(node), path_(std::move(path)), where_(std::move(where)) {
  validate();
}

std::string Reader::path_of(std::string_view key) const {
  return join_path(path_, key);
}

base::SourceLocation Reader::location() const {
  return where_;
}

base::SourceLocation Reader::location_of(std::string_view key) const {
  if (node_.IsMap()) {
    for (const auto& kv : node_)
      if (kv.first.Scalar() == key) return doc_->locate(path_of(key), kv.first);
  }
  return location();
}

void Reader::fail(std::string_view key, const std::string& message) const {
  if (key.empty()) throw base::InputError(location(), path_, message);
  throw base::InputError(location_of(key), path_of(key), message);
}

void Reader::validate() const {
  if (!node_.IsDefined() || node_.IsNull()) {
    for (const Key& k : schema_->keys())
      if (k.is_required)
        throw base::InputError(location(), path_of(k.name),
                               "required key is missing (expected " + k.expected() + ")");
    return;
  }
  if (!node_.IsMap())
    throw base::InputError(
        location(), path_,
        "expected a map with keys " + schema_->key_list() + ", found " + shown(node_));
  std::set<std::string> seen;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar())
      throw base::InputError(doc_->locate(path_, kv.first), path_,
                             "expected a plain key name, found " + shown(kv.first) + " as a key");
    const std::string name = kv.first.Scalar();
    const std::string path = path_of(name);
    const base::SourceLocation where = doc_->locate(path, kv.first);
    const Key* k = schema_->find(name);
    if (k == nullptr) {
      const std::string near = schema_->nearest(name);
      std::string msg = "unknown key";
      if (!near.empty()) msg += "; did you mean '" + near + "'?";
      msg += " (valid keys here: " + schema_->key_list() + ")";
      throw base::InputError(where, path, msg);
    }
    if (!seen.insert(name).second) throw base::InputError(where, path, "key given twice");
    // yaml-cpp nodes are references: never assign one Node to another here.
    const YAML::Node given = kv.second;
    if (k->is_sourced &&
        (!given.IsMap() || !given["value"] || !given["source"] || given.size() != 2 ||
         !given["source"].IsScalar() || given["source"].Scalar().empty()))
      throw base::InputError(where, path,
                             "expected {value: " + k->expected() +
                                 ", source: \"where the value comes from\"}, found " +
                                 shown(given));
    const YAML::Node value = k->is_sourced ? given["value"] : given;
    const base::SourceLocation value_where = doc_->locate(path, value);
    switch (k->kind) {
      case Kind::number: {
        double v = 0;
        if (std::string e = to_number(*k, value, v); !e.empty())
          throw base::InputError(value_where, path, e);
        if (!in_range(*k, v)) {
          double plain = 0;
          const bool has_unit = !base::parse_number(value.Scalar(), plain);
          throw base::InputError(
              value_where, path,
              fmt::format(
                  "expected {}, found {}{}", k->expected(), shown(value),
                  has_unit ? fmt::format(" (= {:g} {})", v, base::si_symbol(k->dimension)) : ""));
        }
        break;
      }
      case Kind::integer: {
        long v = 0;
        if (std::string e = to_integer(*k, value, v); !e.empty())
          throw base::InputError(value_where, path, e);
        if (!in_range(*k, static_cast<double>(v)))
          throw base::InputError(value_where, path,
                                 "expected " + k->expected() + ", found " + shown(value));
        break;
      }
      case Kind::boolean: {
        bool b = false;
        if (!value.IsScalar() || !YAML::convert<bool>::decode(value, b))
          throw base::InputError(value_where, path,
                                 "expected true or false, found " + shown(value));
        break;
      }
      case Kind::text:
        if (!value.IsScalar())
          throw base::InputError(value_where, path, "expected text, found " + shown(value));
        break;
      case Kind::choice: {
        const bool ok = value.IsScalar() && std::find(k->choices.begin(), k->choices.end(),
                                                      value.Scalar()) != k->choices.end();
        if (!ok) {
          std::string msg = "expected " + k->expected() + ", found " + shown(value);
          if (value.IsScalar()) {
            std::string best;
            std::size_t best_d = 3;
            for (const auto& c : k->choices)
              if (std::size_t d = edit_distance(value.Scalar(), c); d < best_d)
                best_d = d, best = c;
            if (!best.empty()) msg += "; did you mean '" + best + "'?";
          }
          throw base::InputError(value_where, path, msg);
        }
        break;
      }
      case Kind::vector: {
        if (!value.IsSequence() || value.size() != 3)
          throw base::InputError(value_where, path,
                                 "expected " + k->expected() + ", found " + shown(value));
        for (std::size_t i = 0; i < 3; ++i) {
          double v = 0;
          const std::string item = path + "[" + std::to_string(i) + "]";
          if (std::string e = to_number(*k, value[i], v); !e.empty())
            throw base::InputError(doc_->locate(item, value[i]), item, e);
        }
        break;
      }
      case Kind::map:
        Reader(doc_, k->element, value, path, where).validate();
        break;
      case Kind::list:
        if (!value.IsSequence())
          throw base::InputError(value_where, path,
                                 "expected " + k->expected() + ", found " + shown(value));
        for (std::size_t i = 0; i < value.size(); ++i) {
          const std::string item = path + "[" + std::to_string(i) + "]";
          if (k->element_kind == Kind::text) {
            if (!value[i].IsScalar())
              throw base::InputError(doc_->locate(item, value[i]), item,
                                     "expected text, found " + shown(value[i]));
          } else {
            Reader(doc_, k->element, value[i], item, doc_->locate(item, value[i])).validate();
          }
        }
        break;
    }
  }
  for (const Key& k : schema_->keys())
    if (k.is_required && seen.count(k.name) == 0)
      throw base::InputError(location(), path_of(k.name),
                             "required key is missing (expected " + k.expected() + ")");
}

const Key& Reader::declared(std::string_view key) const {
  const Key* k = schema_->find(key);
  if (k == nullptr)
    throw std::logic_error("key '" + std::string(key) + "' is not declared in schema '" +
                           schema_->name() + "'");
  return *k;
}

bool Reader::has(std::string_view key) const {
  declared(key);
  return node_.IsMap() && node_[std::string(key)].IsDefined();
}

YAML::Node Reader::value_node(std::string_view key) const {
  const Key& k = declared(key);
  if (!has(key)) return YAML::Node();
  YAML::Node v = node_[std::string(key)];
  return k.is_sourced ? v["value"] : v;
}

YAML::Node Reader::effective(std::string_view key) const {
  const Key& k = declared(key);
  if (has(key)) return value_node(key);
  if (k.default_text) return YAML::Load(*k.default_text);
  throw std::logic_error("key '" + path_of(key) + "' has no value and no default");
}

double Reader::number(std::string_view key) const {
  double v = 0;
  to_number(declared(key), effective(key), v);
  return v;
}

std::optional<double> Reader::maybe_number(std::string_view key) const {
  if (!has(key) && !declared(key).default_text) return std::nullopt;
  return number(key);
}

base::Vec3 Reader::vector(std::string_view key) const {
  const Key& k = declared(key);
  const YAML::Node v = effective(key);
  base::Vec3 out;
  for (std::size_t i = 0; i < 3; ++i)
    to_number(k, v[i], out[static_cast<Eigen::Index>(i)]);
  return out;
}

long Reader::integer(std::string_view key) const {
  long v = 0;
  to_integer(declared(key), effective(key), v);
  return v;
}

bool Reader::boolean(std::string_view key) const {
  declared(key);
  return effective(key).as<bool>();
}

std::string Reader::text(std::string_view key) const {
  declared(key);
  return effective(key).Scalar();
}

std::optional<std::string> Reader::maybe_text(std::string_view key) const {
  if (!has(key) && !declared(key).default_text) return std::nullopt;
  return text(key);
}

std::vector<std::string> Reader::text_list(std::string_view key) const {
  std::vector<std::string> out;
  if (!has(key) && !declared(key).default_text) return out;
  for (const auto& item : effective(key))
    out.push_back(item.Scalar());
  return out;
}

std::string Reader::source(std::string_view key) const {
  const Key& k = declared(key);
  if (!k.is_sourced) throw std::logic_error("key '" + path_of(key) + "' is not sourced");
  if (!has(key)) return "";
  return node_[std::string(key)]["source"].Scalar();
}

Reader Reader::map(std::string_view key) const {
  const Key& k = declared(key);
  if (k.kind != Kind::map) throw std::logic_error("key '" + path_of(key) + "' is not a map");
  return Reader(doc_, k.element, has(key) ? value_node(key) : YAML::Node(), path_of(key),
                location_of(key));
}

std::vector<Reader> Reader::list(std::string_view key) const {
  const Key& k = declared(key);
  std::vector<Reader> out;
  if (k.kind != Kind::list || k.element_kind != Kind::map)
    throw std::logic_error("key '" + path_of(key) + "' is not a list of maps");
  const YAML::Node items = has(key)         ? value_node(key)
                           : k.default_text ? YAML::Load(*k.default_text)
                                            : YAML::Node();
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string item = path_of(key) + "[" + std::to_string(i) + "]";
    out.push_back(Reader(doc_, k.element, items[i], item, doc_->locate(item, items[i])));
  }
  return out;
}

}  // namespace stalk::config
