#include "material/material.h"

#include <algorithm>

#include <fmt/format.h>

#include "base/embedded.h"
#include "config/reader.h"

namespace stalk::material {
namespace {

using base::dim::density;
using base::dim::none;
using base::dim::pressure;

bool is_builtin(const std::filesystem::path& folder) {
  return !folder.empty() && *folder.begin() == std::filesystem::path(base::kEmbeddedRoot);
}

std::optional<config::Document> load_embedded(const std::filesystem::path& path) {
  // "<built-in>/materials/x.yaml" is stored as "materials/x.yaml".
  std::filesystem::path rel = path.lexically_relative(base::kEmbeddedRoot);
  auto text = base::embedded_file(rel.generic_string());
  if (!text) return std::nullopt;
  return config::Document::load_text(std::string(*text), path.generic_string(), path.parent_path());
}

}  // namespace

namespace {

struct MaterialSchema {
  config::Schema s{"material",
                   "A material file, `materials/<name>.yaml`; the name is the file name."};

  MaterialSchema() {
    s.text("description").fallback("\"\"").doc("What the material stands for.");
    s.number("density", density).above(0).required().sourced().doc("Particle density ρ.");
    s.number("shear_modulus", pressure)
        .above(0)
        .required()
        .sourced()
        .doc("Shear modulus G of the particle material (Hertz–Mindlin contact stiffness).");
    s.number("poisson_ratio", none)
        .above(-1)
        .below(0.5)
        .required()
        .sourced()
        .doc("Poisson ratio ν; E = 2G(1 + ν).");
  }
};

}  // namespace

const config::Schema& material_schema() {
  static const MaterialSchema kSchema;
  return kSchema.s;
}

namespace {

// The interaction file and the schema of its list elements, built together.
struct InteractionSchemas {
  config::Schema pair{"interaction pair", "Contact parameters of one unordered pair of materials."};
  config::Schema file{"interactions", "The interaction file, `materials/interactions.yaml`."};

  InteractionSchemas() {
    pair.text_list("materials").required().doc("The two materials, by name (may be equal).");
    pair.number("restitution", none)
        .above(0)
        .at_most(1)
        .required()
        .sourced()
        .doc("Coefficient of restitution e.");
    pair.number("static_friction", none)
        .at_least(0)
        .required()
        .sourced()
        .doc("Coefficient of static (sliding) friction μs.");
    pair.number("rolling_friction", none)
        .at_least(0)
        .required()
        .sourced()
        .doc("Coefficient of rolling friction μr (EDEM standard rolling friction).");
    file.list("pairs", pair).required().doc("One entry per pair of materials.");
  }
};

}  // namespace

const config::Schema& interactions_schema() {
  static const InteractionSchemas kSchemas;
  return kSchemas.file;
}

std::optional<config::Document> Library::find(const std::string& file,
                                              const std::filesystem::path& folder) const {
  // The referring file's folder, the extra folders the user named, a materials/ folder beside
  // the referring file's (specimens/x.yaml finds materials/ of the same tree, so edits apply
  // without a rebuild), and last the compiled-in library.
  std::vector<std::filesystem::path> folders{folder};
  folders.insert(folders.end(), extra_.begin(), extra_.end());
  if (!folder.empty()) folders.push_back(folder.parent_path() / "materials");
  folders.push_back(std::filesystem::path(base::kEmbeddedRoot) / "materials");
  for (const auto& f : folders) {
    if (f.empty()) continue;
    const auto path = f / file;
    if (is_builtin(f)) {
      if (auto d = load_embedded(path)) return d;
    } else if (std::filesystem::is_regular_file(path)) {
      return config::Document::load_file(path);
    }
  }
  return std::nullopt;
}

Material Library::material(const std::string& name, const std::filesystem::path& folder,
                           const base::SourceLocation& where, const std::string& key) const {
  std::string known;
  for (const auto& n : builtin_names())
    known += (known.empty() ? "" : ", ") + n;
  const bool plain = !name.empty() && name.find_first_of("/\\. ") == std::string::npos;
  if (!plain)
    throw base::InputError(where, key,
                           "expected a material name (a file name without folder or '.yaml'), "
                           "found '" +
                               name + "'; built-in materials: " + known);
  std::optional<config::Document> doc;
  if (name != "interactions") doc = find(name + ".yaml", folder);
  if (!doc) {
    std::string searched = "next to the file, in ../materials";
    for (const auto& f : extra_)
      searched += ", in " + f.string();
    throw base::InputError(where, key,
                           "unknown material '" + name + "' (looked for " + name + ".yaml " +
                               searched + " and in the built-in library: " + known + ")");
  }
  try {
    const config::Reader r(*doc, material_schema());
    Material m;
    m.name = name;
    m.description = r.text("description");
    m.density = r.number("density");
    m.shear_modulus = r.number("shear_modulus");
    m.poisson_ratio = r.number("poisson_ratio");
    m.origin = doc->name();
    return m;
  } catch (const base::InputError& e) {
    // Say which key of the referring file asked for the material.
    throw base::InputError(
        e.where(), e.key(),
        e.message() + " (material '" + name + "' named by '" + key + "' at " + where.str() + ")");
  }
}

bool matches_pattern(std::string_view pattern, std::string_view name) {
  const std::size_t star = pattern.find('*');
  if (star == std::string_view::npos) return pattern == name;
  const std::string_view head = pattern.substr(0, star), rest = pattern.substr(star + 1);
  if (!name.starts_with(head)) return false;
  for (std::size_t from = head.size(); from <= name.size(); ++from)
    if (matches_pattern(rest, name.substr(from))) return true;
  return false;
}

namespace {

// "A.B.KEY=VALUE" onto every matching pair of the file, as pairs[i].KEY={value, source}.
void apply_interaction_override(config::Document& doc, const std::string& assignment) {
  const std::string shown = std::string(kInteractionsPrefix) + assignment;
  const base::SourceLocation where{"command line (--set " + shown + ")"};
  const std::size_t eq = assignment.find('=');
  const std::string path = assignment.substr(0, eq);
  const std::size_t dot1 = path.find('.'), dot2 = path.find('.', dot1 + 1);
  if (eq == std::string::npos || dot1 == std::string::npos || dot2 == std::string::npos ||
      path.find('.', dot2 + 1) != std::string::npos)
    throw base::InputError(where, "",
                           "expected --set interactions.MATERIAL.MATERIAL.KEY=VALUE ('*' in a "
                           "material name matches any characters)");
  const std::string a = path.substr(0, dot1), b = path.substr(dot1 + 1, dot2 - dot1 - 1);
  const std::string key = path.substr(dot2 + 1);
  if (key != "restitution" && key != "static_friction" && key != "rolling_friction")
    throw base::InputError(where, key, "expected restitution, static_friction or rolling_friction");
  std::string value = assignment.substr(eq + 1);
  std::string source = "set by --set " + shown;
  std::replace(source.begin(), source.end(), '"', '\'');
  const YAML::Node pairs = doc.root()["pairs"];
  int matched = 0;
  for (std::size_t i = 0; pairs.IsSequence() && i < pairs.size(); ++i) {
    const YAML::Node m = pairs[i]["materials"];
    if (!m.IsSequence() || m.size() != 2) continue;
    const std::string m0 = m[0].as<std::string>(""), m1 = m[1].as<std::string>("");
    if ((matches_pattern(a, m0) && matches_pattern(b, m1)) ||
        (matches_pattern(a, m1) && matches_pattern(b, m0))) {
      doc.apply_override(
          fmt::format("pairs[{}].{}={{value: {}, source: \"{}\"}}", i, key, value, source), shown);
      ++matched;
    }
  }
  if (matched == 0)
    throw base::InputError(
        where, key,
        fmt::format("expected a pair of materials matching {} and {} in {}", a, b, doc.name()));
}

}  // namespace

std::optional<config::Document> Library::interactions_file(
    const std::filesystem::path& folder, const std::vector<std::string>& overrides) const {
  auto doc = find("interactions.yaml", folder);
  if (!doc) {
    if (!overrides.empty())
      throw base::InputError(
          {"command line (--set " + std::string(kInteractionsPrefix) + overrides.front() + ")"}, "",
          "expected an interactions.yaml to apply it to, found none");
    return doc;
  }
  for (const std::string& o : overrides)
    apply_interaction_override(*doc, o);
  return doc;
}

std::vector<InteractionPair> Library::interactions(
    const std::filesystem::path& folder, const std::vector<std::string>& overrides) const {
  std::vector<InteractionPair> out;
  const auto doc = interactions_file(folder, overrides);
  if (!doc) return out;
  const config::Reader r(*doc, interactions_schema());
  for (const auto& p : r.list("pairs")) {
    const auto names = p.text_list("materials");
    if (names.size() != 2) p.fail("materials", "expected a list of two material names");
    InteractionPair ip;
    ip.materials = {std::min(names[0], names[1]), std::max(names[0], names[1])};
    ip.restitution = p.number("restitution");
    ip.static_friction = p.number("static_friction");
    ip.rolling_friction = p.number("rolling_friction");
    for (const auto& other : out)
      if (other.materials == ip.materials)
        p.fail("materials", "this pair of materials is listed twice");
    out.push_back(ip);
  }
  return out;
}

std::vector<std::string> Library::builtin_names() {
  std::vector<std::string> names;
  for (const auto& f : base::embedded_files()) {
    std::filesystem::path p(f.path);
    if (p.parent_path() == "materials" && p.extension() == ".yaml" && p.stem() != "interactions")
      names.push_back(p.stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace stalk::material
