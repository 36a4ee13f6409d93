// The resolved description of a specimen: what a specimen YAML says, with defaults applied,
// units converted to SI, materials loaded and every cross-field rule checked. Building from a
// SpecimenSpec cannot fail on input; everything that can be wrong is reported by read_spec().
//
// Geometry (DESIGN §4): z is the stalk axis, cross-sections lie in the xy-plane, the first
// section is centred at the origin and sections follow one particle diameter apart up to the
// specimen length. The wall is a list of layers from the outside in, each a material and a
// number of rings; node sections carry their own layer list and may have a filled diaphragm.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "config/document.h"
#include "config/schema.h"
#include "material/material.h"

namespace stalk::specimen {

enum class Shape { circle, ellipse };

struct OutlineSpec {
  Shape shape = Shape::circle;
  double diameter_x = 0.0;  ///< outer diameter along x at z = 0 (m)
  double diameter_y = 0.0;  ///< outer diameter along y at z = 0 (m)
  double end_scale = 1.0;   ///< outline at z = length over outline at z = 0 (linear taper)
  double bow = 0.0;         ///< initial crookedness: the axis' offset along x at z = L/2 (m)

  /// Outline scale factor at axial position z of a specimen of length L.
  double scale_at(double z, double length) const {
    return 1.0 + (end_scale - 1.0) * (length > 0 ? z / length : 0.0);
  }
  /// Offset along x of the section at z: a half sine wave, e sin(π z / L), zero at both ends.
  double bow_at(double z, double length) const {
    return bow > 0 && length > 0 ? bow * std::sin(std::numbers::pi * z / length) : 0.0;
  }
};

struct LayerSpec {
  std::string name;  ///< defaults to the material name
  int material = 0;  ///< index into SpecimenSpec::materials
  int rings = 1;
};

/// Bond parameters, each optional so that families and nodes can override a subset.
struct BondValues {
  std::optional<double> normal_stiffness;        ///< Sn, N/m^3
  std::optional<double> shear_stiffness;         ///< St, N/m^3
  std::optional<double> critical_normal_stress;  ///< σc, Pa
  std::optional<double> critical_shear_stress;   ///< τc, Pa
  std::optional<double> radius;                  ///< R_B, m (absolute)
  std::optional<double> disk_scale;              ///< R_B = disk_scale · min(r_i, r_j)

  /// `over` wins where it has a value; radius and disk_scale replace each other.
  BondValues merged(const BondValues& over) const;
  bool empty() const;
};

struct FamilySpec {
  std::string name;
  std::array<int, 2> materials{0, 0};  ///< material indices, sorted
  BondValues values;
};

struct NodeSpec {
  int index = 0;               ///< position in the file's list (names node families)
  base::SourceLocation where;  ///< of the node entry, for checks made while building
  double position = 0.0;       ///< centre z (m)
  double length = 0.0;         ///< axial extent (m)
  std::vector<LayerSpec> layers;
  std::optional<int> diaphragm;  ///< material filling the cavity, if any
  BondValues bonds;              ///< overrides for bonds inside this node
};

struct ScatterSpec {
  double stiffness_range = 0.0;           ///< Sn, St scaled by U(1 − range, 1 + range)
  double strength_weibull_modulus = 0.0;  ///< 0: off; else σc, τc scaled by Weibull(m), mean 1
  std::uint64_t seed = 1;
};

/// Axial against transverse bonds (fibres along the stalk, docs/theory.md §7): a bond whose
/// direction makes cosine c with z has Sn, St × stiffness_ratio^w(c) and σc, τc ×
/// strength_ratio^w(c), w(c) = (3c² − 1)/3 (the second Legendre polynomial, × 2/3): a bond
/// along z takes ratio^(2/3), one across z ratio^(−1/3), so the two differ by the ratio and the
/// log-mean over isotropic directions is unchanged.
struct AnisotropySpec {
  double stiffness_ratio = 1.0;
  double strength_ratio = 1.0;

  static double weight(double axial_cosine) { return axial_cosine * axial_cosine - 1.0 / 3.0; }
};

/// Moisture content and its law (docs/theory.md §7): the bond values hold at `reference`;
/// at `content` (wet basis) Sn, St × exp(−k_E Δ) and σc, τc × exp(−k_σ Δ), with Δ = 100
/// (content − reference) in percentage points (the log-linear law of wood, Wood Handbook
/// eq. 5-5).
struct MoistureSpec {
  bool given = false;
  double content = 0.0, reference = 0.0;
  double stiffness_sensitivity = 0.0;  ///< k_E, per percentage point
  double strength_sensitivity = 0.0;   ///< k_σ, per percentage point

  double points() const { return 100.0 * (content - reference); }
  double stiffness_factor() const { return std::exp(-stiffness_sensitivity * points()); }
  double strength_factor() const { return std::exp(-strength_sensitivity * points()); }
};

struct SpecimenSpec {
  std::string name;
  std::string description;
  std::string origin;  ///< file it was read from
  double length = 0.0;
  double particle_radius = 0.0;
  double contact_radius = 0.0;
  OutlineSpec outline;
  std::vector<LayerSpec> layers;  ///< internode wall, outside in
  std::vector<NodeSpec> nodes;    ///< sorted by position, not overlapping
  BondValues bonds;               ///< defaults for every family
  std::vector<FamilySpec> families;
  ScatterSpec scatter;
  AnisotropySpec anisotropy;
  MoistureSpec moisture;
  std::vector<material::Material> materials;
  /// Legal but probably unintended input (one line each, file:line:column first).
  std::vector<std::string> warnings;

  /// Index of a material by name, or -1.
  int material_index(const std::string& name) const;
};

const config::Schema& specimen_schema();

/// Reads and checks a specimen document. Materials are found through `library`, first next to
/// the document. Every problem is an InputError naming the file, line, key and expectation.
SpecimenSpec read_spec(const config::Document& doc, const material::Library& library);

/// Depth below the outline of the centres of ring k (0 = outermost): r + 2 r k.
inline double ring_depth(double particle_radius, int k) {
  return particle_radius + 2.0 * particle_radius * k;
}

/// Smallest radius of curvature of the outline at scale s: D/2 for a circle, b²/a for an
/// ellipse with semi-axes a ≥ b.
double min_curvature_radius(const OutlineSpec& outline, double scale);

/// Whether ring k fits the outline at scale s: its centre curve at depth d_k stays smooth
/// (d_k < b²/a) and its particles leave the axis clear (d_k + r ≤ b, b the smaller
/// semi-axis). For a circle both say ρ_k = D/2 − d_k ≥ r.
bool ring_fits(const OutlineSpec& outline, double scale, double r, int k);

/// The most rings that fit the outline at scale s.
int max_rings(const OutlineSpec& outline, double scale, double r);

/// An upper bound on the particles of one cross-section (wall rings, and the cavity when
/// filled); used to refuse specimens too large to build before building them.
double section_particle_bound(const OutlineSpec& outline, double scale, double r, int n_rings,
                              bool is_filled);

/// The most particles a specimen may have (about 1.5 GB of columns with its bonds).
inline constexpr double kMaxParticles = 5.0e6;
/// The most particles a diaphragm may place in one cross-section.
inline constexpr double kMaxCavityParticles = 2.0e4;

}  // namespace stalk::specimen
