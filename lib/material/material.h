// Materials and interaction pairs.
//
// A material is given as EDEM gives it: density ρ, shear modulus G and Poisson ratio ν, with
// Young's modulus derived as E = 2G(1 + ν). Interaction parameters (coefficient of
// restitution, static and rolling friction) belong to unordered pairs of materials. Every
// value carries its source, so that a default that stands in for an unpublished measurement
// says so (DESIGN §10).
//
//   # materials/tomato_bast.yaml
//   description: Tomato stalk rind (epidermis, cortex and vascular ring).
//   density: {value: 1000 kg/m^3, source: "assumption: ..."}
//   shear_modulus: {value: 10 MPa, source: "..."}
//   poisson_ratio: {value: 0.2, source: "Gao et al. 2024, Sect. 2.2 (assumed)"}
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "config/document.h"
#include "config/schema.h"

namespace stalk::material {

struct Material {
  std::string name;
  std::string description;
  double density = 0.0;        ///< kg/m^3
  double shear_modulus = 0.0;  ///< Pa
  double poisson_ratio = 0.0;
  std::string origin;  ///< the file it was read from

  double youngs_modulus() const { return 2.0 * shear_modulus * (1.0 + poisson_ratio); }
};

struct InteractionPair {
  std::array<std::string, 2> materials;  ///< sorted by name
  double restitution = 0.0;
  double static_friction = 0.0;
  double rolling_friction = 0.0;
};

/// The prefix of an override that reaches the interaction pairs (Library::interactions).
inline constexpr std::string_view kInteractionsPrefix = "interactions.";

/// Whether a material name matches a pattern in which '*' stands for any run of characters.
bool matches_pattern(std::string_view pattern, std::string_view name);

const config::Schema& material_schema();
const config::Schema& interactions_schema();

/// Finds material files by name: first `<folder>/<name>.yaml` next to the file that refers to
/// it, then in each extra folder, then in `<folder>/../materials/`, then the built-in library
/// (materials/ of the source tree, compiled in). Folders under the built-in root are looked
/// up in the embedded files.
class Library {
 public:
  explicit Library(std::vector<std::filesystem::path> extra_folders = {})
      : extra_(std::move(extra_folders)) {}

  /// Loads and validates a material; an unknown name is an InputError at `where`.
  Material material(const std::string& name, const std::filesystem::path& folder,
                    const base::SourceLocation& where, const std::string& key) const;
  /// All interaction pairs of `interactions.yaml`, found the same way, with `overrides` applied:
  /// "A.B.KEY=VALUE" sets KEY (restitution, static_friction, rolling_friction) of every pair
  /// whose two materials match the patterns A and B, in either order; '*' in a pattern stands
  /// for any run of characters ("tomato_*.steel.restitution=0.3"). A pattern pair that matches
  /// no pair, or a value out of range, is an InputError naming the --set.
  std::vector<InteractionPair> interactions(const std::filesystem::path& folder,
                                            const std::vector<std::string>& overrides = {}) const;
  /// The interaction file `interactions` reads, with the overrides applied (none: no file).
  std::optional<config::Document> interactions_file(
      const std::filesystem::path& folder, const std::vector<std::string>& overrides = {}) const;
  /// Names of the built-in materials, sorted.
  static std::vector<std::string> builtin_names();

 private:
  std::optional<config::Document> find(const std::string& file,
                                       const std::filesystem::path& folder) const;

  std::vector<std::filesystem::path> extra_;
};

}  // namespace stalk::material
