// Declarations of every key of a specimen file. docs/specimen-format.md is generated from
// these (stalk explain --markdown) and a test keeps the two equal.
#include "specimen/specimen_spec.h"

namespace stalk::specimen {
namespace {

using base::dim::length;
using base::dim::none;
using base::dim::pressure;
using base::dim::stiffness_per_area;

// The bond parameters; `defaults` (the `bonds` map) requires the four values, overrides do not.
void declare_bond_values(config::Schema& s, const std::string& scope, bool defaults = false) {
  const auto need = [defaults](config::Key& k) -> config::Key& {
    return defaults ? k.required() : k;
  };
  need(s.number("normal_stiffness", stiffness_per_area).above(0))
      .doc("Normal stiffness per unit area Sn of the parallel bond" + scope + ".");
  need(s.number("shear_stiffness", stiffness_per_area).above(0))
      .doc("Shear stiffness per unit area St" + scope + ".");
  need(s.number("critical_normal_stress", pressure).above(0))
      .doc("Tensile strength σc: the bond breaks when fn/A + |Mb|·R_B/I ≥ σc" + scope + ".");
  need(s.number("critical_shear_stress", pressure).above(0))
      .doc("Shear strength τc: the bond breaks when |Fs|/A + |Mt|·R_B/J ≥ τc" + scope + ".");
  s.number("radius", length)
      .above(0)
      .doc("Bond radius R_B, absolute (the paper's 1.0611 mm)" + scope +
           ". Give this or disk_scale.");
  s.number("disk_scale", none)
      .above(0)
      .at_most(10)
      .doc(
          "Bond radius as a multiple of the smaller physical radius (EDEM Bonding V2 disk "
          "scale)" +
          scope + ". Give this or radius.");
}

struct SpecimenSchemas {
  config::Schema particle{"particle", "Particle size, the same for every sphere."};
  config::Schema outline{"outline",
                         "Outer shape of the cross-section at z = 0, with an optional "
                         "linear taper along z."};
  config::Schema layer{"layer",
                       "One layer of the wall: a material and a number of rings of "
                       "particles. Layers are listed from the outside in."};
  config::Schema family{"bond family",
                        "Bond parameters of one unordered pair of materials; "
                        "keys left out take the values under `bonds`."};
  config::Schema node_bonds{"node bonds",
                            "Bond parameters for bonds with both particles in this "
                            "node; keys left out keep the family's values."};
  config::Schema node{"node",
                      "A node section: the stations whose z lies within length/2 of "
                      "position take this layer list instead of the internode one."};
  config::Schema scatter{"scatter", "Seeded random scatter of bond parameters; off by default."};
  config::Schema anisotropy{"anisotropy",
                            "Axial against transverse bonds (fibres along the stalk); "
                            "isotropic by default."};
  config::Schema moisture{"moisture",
                          "The specimen's moisture content and how the bond values follow "
                          "it; absent: the bond values as given."};
  config::Schema bonds{"bonds",
                       "Parallel bonds, formed once between every pair of particles "
                       "whose contact spheres overlap. These values are the defaults of "
                       "every bond family."};
  config::Schema root{"specimen", "A specimen file (`specimens/*.yaml`)."};

  SpecimenSchemas() {
    particle.number("radius", length)
        .above(0)
        .required()
        .doc("Physical radius r of every particle (overlap and mass).");
    particle.number("contact_radius", length)
        .above(0)
        .doc("Contact radius rc, r ≤ rc ≤ 2r (detection and bond forming). Default: the radius.");

    outline.choice("shape", {"circle", "ellipse"}).fallback("circle").doc("Outline shape.");
    outline.number("diameter", length).above(0).doc("Outer diameter D of a circle.");
    outline.number("diameter_x", length).above(0).doc("Outer diameter of an ellipse along x.");
    outline.number("diameter_y", length)
        .above(0)
        .doc("Outer diameter of an ellipse along y (the loading direction).");
    outline.number("end_scale", none)
        .above(0)
        .at_most(2)
        .fallback("1")
        .doc("Outline at z = length divided by the outline at z = 0 (linear taper; 1: none).");
    outline.number("bow", length)
        .at_least(0)
        .fallback("0 m")
        .doc(
            "Initial crookedness: every section is shifted along x by bow · sin(π z / length), "
            "a half sine wave with this offset at mid-length and none at the ends (0: a "
            "straight stalk). At most length / 10, and at most length · √(rc² − r²) / (π r), so "
            "that the axial neighbours of consecutive stations still bond.");

    layer.text("material")
        .required()
        .doc(
            "Material name: <name>.yaml next to the specimen file, then in each --materials "
            "folder, then in ../materials beside the specimen's folder, then built in.");
    layer.integer("rings").at_least(1).at_most(50).fallback("1").doc(
        "Number of rings of particles in this layer.");
    layer.text("name").doc("Layer label in outputs. Default: the material name.");

    family.text_list("materials").required().doc("The two materials of the pair (may be equal).");
    family.text("name").doc("Family label in outputs. Default: `<material>-<material>`.");
    declare_bond_values(family, " (this family)");

    declare_bond_values(node_bonds, " (inside this node)");

    node.number("position", length).required().doc("Axial position z of the node's centre.");
    node.number("length", length).above(0).required().doc("Axial extent of the node.");
    node.list("layers", layer).required().doc("Wall layers at the node, outside in.");
    node.text("diaphragm")
        .doc(
            "Material that fills the cavity across the node: further rings while they fit, "
            "then an advancing front of particles, each touching two placed ones, in what is "
            "left. Every diaphragm particle must bond to the wall. Absent: hollow.");
    node.map("bonds", node_bonds).doc("Bond overrides inside the node.");

    scatter.number("stiffness_range", none)
        .at_least(0)
        .below(1)
        .fallback("0")
        .doc(
            "Each bond's Sn and St are scaled by one factor drawn from U(1 − range, 1 + range) "
            "(EDEM's stiffness range).");
    scatter.number("strength_weibull_modulus", none)
        .at_least(0)
        .at_most(100)
        .fallback("0")
        .doc(
            "Weibull modulus m of bond strength; each bond's σc and τc are scaled by one "
            "Weibull(m) factor of mean 1. 0: no scatter; otherwise m >= 0.5.");
    scatter.integer("seed").at_least(0).at_most(9.0e15).fallback("1").doc(
        "Seed of the scatter; the same seed gives the same specimen, bit for bit.");

    const auto ratio = [&](const char* key, const std::string& what) {
      anisotropy.number(key, none).above(0).at_most(100).fallback("1").doc(
          what +
          " of a bond along the stalk axis over those of a bond across it. A bond whose "
          "direction makes cosine c with z is scaled by ratio^((3c² − 1)/3): along z "
          "ratio^(2/3), across z ratio^(−1/3). 1: isotropic.");
    };
    ratio("stiffness_ratio", "Sn and St");
    ratio("strength_ratio", "σc and τc");

    moisture.number("content", none)
        .at_least(0)
        .below(1)
        .required()
        .doc("Moisture content of the specimen, wet basis (water mass over fresh mass).");
    moisture.number("reference", none)
        .at_least(0)
        .below(1)
        .doc("Moisture content at which the bond values under `bonds` hold. Default: content.");
    const auto sensitivity = [&](const char* key, const std::string& what) {
      moisture.number(key, none).at_least(-1).at_most(1).fallback("0").doc(
          "Fall of ln " + what + " per percentage point of moisture above the reference: " + what +
          " × exp(−k · 100 (content − reference)).");
    };
    sensitivity("stiffness_sensitivity", "Sn, St");
    sensitivity("strength_sensitivity", "σc, τc");

    declare_bond_values(bonds, "", true);
    bonds.list("families", family)
        .fallback("[]")
        .doc("Per-pair overrides. Pairs not listed take the values above.");
    bonds.map("scatter", scatter).doc("Random scatter of bond parameters.");
    bonds.map("anisotropy", anisotropy).doc("Axial against transverse bond values.");

    root.text("name").required().doc("Specimen name, used in outputs.");
    root.text("description")
        .fallback("\"\"")
        .doc(
            "Free text: what the specimen stands for "
            "and where its numbers come from.");
    root.number("length", length).above(0).required().doc("Specimen length along z.");
    root.map("particle", particle).required().doc("Particle size.");
    root.map("outline", outline).required().doc("Cross-section outline.");
    root.list("layers", layer).required().doc("Internode wall layers, outside in.");
    root.list("nodes", node).fallback("[]").doc("Node sections.");
    root.map("bonds", bonds).required().doc("Bond parameters.");
    root.map("moisture", moisture).doc("Moisture content and its effect on the bonds.");
  }
};

}  // namespace

const config::Schema& specimen_schema() {
  static const SpecimenSchemas kSchemas;
  return kSchemas.root;
}

}  // namespace stalk::specimen
