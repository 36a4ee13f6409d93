// Declarations of every key of a blind-test file.
#include "diagnose/blind_schema.h"

namespace stalk::diagnose {
namespace {

using base::dim::none;

struct BlindSchemas {
  config::Schema moisture{"blind-test moisture",
                          "The moisture content the specimens of one load case were tested at."};
  config::Schema truth{"blind-test truth", "How the truth models differ from the diagnosis'."};
  config::Schema targets{"blind-test targets", "What the score must reach."};
  config::Schema blind{"blind test", "A blind-test file for `stalk blind-test`."};

  BlindSchemas() {
    truth.text_list("set").doc(
        "Overrides of the truth model on top of the diagnosis' base model, every load case "
        "(another particle size: `specimen.particle.radius=1.1 mm`).");
    truth.integer("specimens")
        .at_least(2)
        .at_most(50)
        .fallback("4")
        .doc("Specimens (replicate curves) per load case of each dataset.");
    truth.number("diameter_cv", none)
        .at_least(0)
        .below(0.3)
        .fallback("0.03")
        .doc("Specimen-to-specimen scatter of the outer diameter: D₀ (1 + cv ξ), ξ ~ N(0, 1).");
    truth.number("stiffness_scatter", none)
        .at_least(0)
        .below(1)
        .fallback("0.1")
        .doc("Each specimen's bond stiffness scatter (specimen.bonds.scatter.stiffness_range).");
    truth.number("stiffness_cv", none)
        .at_least(0)
        .below(0.5)
        .fallback("0")
        .doc(
            "Specimen-to-specimen scatter of the bond stiffnesses: each specimen's Sn and St are "
            "the model's × (1 + cv ξ), ξ ~ N(0, 1).");
    truth.number("strength_cv", none)
        .at_least(0)
        .below(0.5)
        .fallback("0")
        .doc(
            "Specimen-to-specimen scatter of the bond strengths: each specimen's σc and τc are "
            "the model's × (1 + cv ξ).");
    truth.number("noise", none)
        .at_least(0)
        .below(0.2)
        .fallback("0.003")
        .doc("Measurement noise: SD of a Gaussian on every force row, a fraction of the peak.");
    truth.number("toe", base::dim::length)
        .at_least(0)
        .fallback("0 mm")
        .doc(
            "Mean seating toe t̄: each specimen's t ~ U(t̄/2, 3t̄/2) adds t (1 − e^(−F/F_t)) to "
            "the recorded displacement.");
    moisture.text("data").required().doc("The diagnosis' dataset load case (its `data`).");
    moisture.number("content", none)
        .at_least(0)
        .below(1)
        .required()
        .doc("Mean moisture content of its specimens, wet basis.");
    moisture.number("sd", none)
        .at_least(0)
        .below(0.2)
        .fallback("0")
        .doc("SD of a specimen's content about the mean (each drawn from a normal).");
    truth.list("moisture", moisture)
        .fallback("[]")
        .doc(
            "Per load case, the moisture content its specimens were tested at, written into the "
            "datasets' metadata; every load case or none. The truth's bonds follow it only "
            "where the truth is the moisture effect (theory §7).");
    truth.number("toe_force", none)
        .above(0)
        .at_most(1)
        .fallback("0.05")
        .doc("F_t of the seating toe, a fraction of the curve's peak force.");
    truth.number("bow_sd", base::dim::length)
        .at_least(0)
        .fallback("0 mm")
        .doc(
            "Specimen-to-specimen scatter of the initial crookedness: each specimen's bow is "
            "|e₀ + sd ξ|, at most e₀ + 3 sd, with e₀ the truth model's `specimen.outline.bow` "
            "(which it must then give); 0: every specimen has the model's bow.");
    truth.integer("refit").at_least(0).at_most(10).fallback("0").doc(
        "Steps of the refit that measures a truth's level (theory §24.2): the truth model's "
        "absorbed base parameters fitted to its shift by trust-region steps, a run each, and "
        "the strength set on what is left; 0: the level of the linear fit alone.");

    targets.number("min_level", none)
        .above(0)
        .fallback("2")
        .doc("The targets count the effect datasets at this level (replicate SDs) or more.");
    targets.number("top1", none)
        .at_least(0)
        .at_most(1)
        .fallback("0.8")
        .doc("Share of effect datasets whose true effect the ranking puts first.");
    targets.number("top3", none)
        .at_least(0)
        .at_most(1)
        .fallback("0.95")
        .doc("Share whose true effect the ranking puts in its first three.");
    targets.number("null_false_positive", none)
        .at_least(0)
        .at_most(1)
        .fallback("0.1")
        .doc("Most null datasets whose verdict names an effect.");
    targets.number("closure_ratio", none)
        .at_least(0)
        .fallback("0.7")
        .doc("Least mean ratio of the diagnosis' gap closure to the oracle's.");

    blind.text("name").required().doc("Name (its default output folder out/NAME).");
    blind.text("description").doc("One line about the blind test.");
    blind.text("diagnosis")
        .required()
        .doc(
            "The diagnosis file run on every dataset, relative to this file (its `dataset`, "
            "`signatures` and `workers` are replaced and the base model's calibration is added "
            "to each load case's `set`; its base model, load cases and features are the "
            "test's).");
    blind.map("truth", truth).doc("The truth models and the lab's scatter.");
    blind.text_list("effects").doc(
        "Truth effects from the diagnosis' effects, one per dataset (default: none).");
    blind.text_list("outside").doc(
        "Truth effects of the library the diagnosis' `effects` leave out (default: none).");
    blind.text_list("levels")
        .fallback("[1, 2, 4]")
        .doc(
            "Strengths of every truth effect, in replicate SDs: the strength whose change of the "
            "compared rows, less what recalibrating the base parameters absorbs, has that norm "
            "(each row in its replicate SD).");
    blind.integer("nulls").at_least(0).at_most(100).fallback("2").doc("Datasets with no effect.");
    blind.integer("seed").at_least(0).at_most(1000000).fallback("1").doc(
        "Seed of the datasets' order, scatter, toe and noise.");
    blind.integer("workers").at_least(0).at_most(256).fallback("0").doc(
        "Runs at once, one thread each (0: every core).");
    blind.map("targets", targets).doc("What the score must reach.");
  }
};

}  // namespace

const config::Schema& blind_test_schema() {
  static const BlindSchemas kSchemas;
  return kSchemas.blind;
}

}  // namespace stalk::diagnose
