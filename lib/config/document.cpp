#include "config/document.h"

#include <charconv>
#include <fstream>
#include <optional>
#include <sstream>

#include "base/embedded.h"

namespace stalk::config {
namespace {

base::InputError parse_error(const std::string& name, const YAML::Exception& e) {
  return {{name, e.mark.line + 1, e.mark.column + 1}, "", "malformed YAML: " + e.msg};
}

// Splits "a.b[1].c" or "a.b.1.c" into its parts; "" when a part is empty ("a..b", "a.").
std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::string part;
  bool after_index = false;  // just closed "[N]": a '.' or '[' or the end must follow
  for (std::size_t k = 0; k < path.size(); ++k) {
    const char c = path[k];
    if (c == '.' || c == '[') {
      if (part.empty() && !after_index) return {};
      if (!part.empty()) parts.push_back(part);
      part.clear();
      after_index = false;
      if (c == '[') {
        const auto close = path.find(']', k);
        if (close == std::string::npos || close == k + 1) return {};
        parts.push_back(path.substr(k + 1, close - k - 1));
        k = close;
        after_index = true;
      }
    } else if (c == ']') {
      return {};
    } else {
      if (after_index) return {};
      part += c;
    }
  }
  if (part.empty() && !after_index) return {};
  if (!part.empty()) parts.push_back(part);
  return parts;
}

bool is_index(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

// The list index a path part names, or none when it is not an index of a list of `size`.
std::optional<std::size_t> element(const std::string& part, std::size_t size) {
  std::size_t k = 0;
  const auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), k);
  if (!is_index(part) || ec != std::errc{} || ptr != part.data() + part.size() || k >= size)
    return std::nullopt;
  return k;
}

}  // namespace

std::string Document::read_file(const std::filesystem::path& path) {
  if (std::filesystem::is_directory(path))
    throw base::InputError({path.string()}, "", "expected a YAML file, found a folder");
  std::ifstream in(path);
  if (!in || !std::filesystem::is_regular_file(path))
    throw base::InputError({path.string()}, "", "cannot read the file (does it exist?)");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

Document Document::load_file(const std::filesystem::path& path) {
  // An absolute folder, so that its parent (where ../materials lives) is a real folder.
  return load_text(read_file(path), path.string(), std::filesystem::absolute(path).parent_path());
}

std::optional<Document> Document::load_embedded(const std::string& path) {
  const auto text = base::embedded_file(path);
  if (!text) return std::nullopt;
  const std::filesystem::path name = std::filesystem::path(base::kEmbeddedRoot) / path;
  return load_text(std::string(*text), name.generic_string(), name.parent_path());
}

Document Document::load_text(const std::string& text, std::string name,
                             std::filesystem::path folder) {
  Document d;
  d.name_ = std::move(name);
  d.folder_ = std::move(folder);
  try {
    YAML::Node parsed = YAML::Load(text);
    d.root_.reset(parsed.IsDefined() && !parsed.IsNull() ? parsed
                                                         : YAML::Node(YAML::NodeType::Map));
  } catch (const YAML::Exception& e) {
    throw parse_error(d.name_, e);
  }
  return d;
}

void Document::apply_override(const std::string& assignment) {
  apply_override(assignment, assignment);
}

void Document::apply_override(const std::string& assignment, const std::string& shown_as) {
  const base::SourceLocation where{"command line (--set " + shown_as + ")"};
  const auto eq = assignment.find('=');
  if (eq == std::string::npos)
    throw base::InputError(where, "", "expected --set KEY.PATH=VALUE, found no '='");
  if (eq == 0)
    throw base::InputError(where, "", "expected --set KEY.PATH=VALUE, found no key before '='");
  const std::string key = assignment.substr(0, eq);
  const std::vector<std::string> parts = split_path(key);
  if (parts.empty())
    throw base::InputError(where, "",
                           "expected --set KEY.PATH=VALUE with names joined by '.' and list "
                           "indices as [N], found the key '" +
                               key + "'");
  YAML::Node value(YAML::NodeType::Null);
  try {
    value.reset(YAML::Load(assignment.substr(eq + 1)));
  } catch (const YAML::Exception& e) {
    throw base::InputError(where, key, "the value is not valid YAML: " + e.msg);
  }
  // Walk down, creating maps where keys are missing; list elements must already exist.
  std::vector<YAML::Node> chain{root_};
  for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
    YAML::Node here = chain.back();
    const std::string& p = parts[k];
    if (here.IsSequence()) {
      const auto index = element(p, here.size());
      if (!index)
        throw base::InputError(
            where, key,
            "'" + p + "' is not an element of a list of " + std::to_string(here.size()));
      chain.push_back(here[*index]);
    } else if (here.IsScalar()) {
      throw base::InputError(where, key,
                             "cannot set a key below the plain value '" + here.Scalar() + "'");
    } else {
      if (!here[p]) here[p] = YAML::Node(YAML::NodeType::Map);
      chain.push_back(here[p]);
    }
  }
  YAML::Node parent = chain.back();
  const std::string& last = parts.empty() ? key : parts.back();
  if (parent.IsSequence()) {
    const auto index = element(last, parent.size());
    if (!index) throw base::InputError(where, key, "'" + last + "' is not an element of the list");
    parent[*index] = value;
  } else if (parent.IsMap() || parent.IsNull()) {
    parent[last] = value;
  } else {
    throw base::InputError(where, key,
                           "cannot set a key below the plain value '" + parent.Scalar() + "'");
  }
  // Store the path in the canonical form the reader uses: a.b[1].c
  std::string canonical;
  for (const auto& p : parts)
    canonical += is_index(p) ? "[" + p + "]" : (canonical.empty() ? p : "." + p);
  // A later --set replaces what earlier ones put below the same key.
  std::erase_if(overrides_, [&](const auto& o) {
    const std::string& p = o.first;
    return p.compare(0, canonical.size(), canonical) == 0 &&
           (p.size() == canonical.size() || p[canonical.size()] == '.' ||
            p[canonical.size()] == '[');
  });
  overrides_[canonical] = shown_as;
}

base::SourceLocation Document::locate(const std::string& key_path, const YAML::Node& node) const {
  // The longest override that is a prefix of the path explains it.
  for (auto it = overrides_.rbegin(); it != overrides_.rend(); ++it) {
    const std::string& p = it->first;
    if (key_path.compare(0, p.size(), p) == 0 &&
        (key_path.size() == p.size() || key_path[p.size()] == '.' || key_path[p.size()] == '['))
      return {"command line (--set " + it->second + ")"};
  }
  // Maps that a --set created on its way down have no place in the file.
  if (!node.IsDefined() || node.Mark().is_null())
    for (const auto& [p, text] : overrides_)
      if (p.compare(0, key_path.size(), key_path) == 0 &&
          (p.size() == key_path.size() || p[key_path.size()] == '.' || p[key_path.size()] == '['))
        return {"command line (--set " + text + ")"};
  if (node.IsDefined() && node.Mark().line >= 0)
    return {name_, node.Mark().line + 1, node.Mark().column + 1};
  return {name_};
}

}  // namespace stalk::config
