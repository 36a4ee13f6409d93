// Declarations of every key of a dataset (dataset.yaml, metadata.yaml) and a diagnosis file.
#include "diagnose/dataset_schema.h"

namespace stalk::diagnose {
namespace {

using base::dim::none;

struct DatasetSchemas {
  config::Schema dataset{"dataset", "dataset.yaml at the top of a dataset folder (optional)."};
  config::Schema specimen{"dataset specimen", "One tested specimen: its curve and metadata."};
  config::Schema summary{"summary value",
                         "A published value of a quantity, where curves are missing."};
  config::Schema metadata{"load-case metadata",
                          "metadata.yaml in a dataset's load-case folder, beside its curves."};
  config::Schema diag_case{"diagnosis load case", "A dataset load case and the model's."};
  config::Schema absorb{"absorbed parameter",
                        "A base parameter a recalibration may move (it can absorb a gap)."};
  config::Schema replicates{"model replicates", "Repeats of each model run (its scatter)."};
  config::Schema diagnosis{"diagnosis", "A diagnosis file for `stalk diagnose`."};

  DatasetSchemas() {
    dataset.text("name").doc("Name of the dataset (default: the folder's name).");
    dataset.text("description").doc("Where the data come from.");

    specimen.text("id").required().doc("The specimen's label, unique in the load case.");
    specimen.text("curve").required().doc(
        "Its force–displacement curve: CSV with `displacement` and `force` columns (a header "
        "row), relative to the metadata file.");
    specimen.number("diameter", base::dim::length).above(0).doc("Measured outer diameter.");
    specimen.number("wall", base::dim::length).above(0).doc("Measured wall thickness.");
    specimen.choice("section", {"node", "internode"}).doc("Where the specimen was loaded.");
    specimen.number("moisture", none)
        .at_least(0)
        .below(1)
        .doc("Moisture content, wet basis (water mass over fresh mass).");
    specimen.number("speed", base::dim::velocity).above(0).doc("Loading speed of the test.");

    summary.text("feature").required().doc(
        "A curve feature (`peak_force`, `initial_stiffness`, ...) or a result of the test as "
        "the study table names it (`shear.strength`, `tension.modulus`).");
    summary.text("mean").doc("The mean, with its unit.");
    summary.text("sd").doc("The standard deviation, with its unit (with `mean`).");
    summary.text_list("range").doc(
        "Instead of `mean`: the range [low, high] the source prints (mean = midpoint, SD = "
        "range/d2(n), or range/4 without n).");
    summary.integer("n").at_least(1).doc("Number of specimens behind the value.");
    summary.text("source").doc("Where the value is published.");

    metadata.text("test").required().doc(
        "The test: shear, bend, tension or compress (axial and radial compression are both "
        "compress), checked against the diagnosis' load case.");
    metadata.text("description").doc("What was tested, how.");
    metadata.text("displacement_unit").doc("Unit of the curves' displacement column (`mm`).");
    metadata.text("force_unit").doc("Unit of the curves' force column (`N`).");
    metadata.list("specimens", specimen).doc("One entry per replicate curve.");
    metadata.list("summaries", summary).doc("Published summary values.");

    diag_case.text("data").required().doc("The dataset's load-case folder.");
    diag_case.text("case").required().doc(
        "The model's load case: built-in (`shear`, `bend`, ...) or a file relative to this "
        "file.");
    diag_case.text_list("set").doc("Overrides of this load case only, as --set KEY=VALUE.");
    diag_case.boolean("held_out")
        .fallback("false")
        .doc(
            "Keep it out of the attribution and recalibration; its gap is reported before and "
            "after.");
    absorb.text("key").required().doc("Key path, as --set takes it.");
    absorb.number("step", none)
        .above(0)
        .at_most(0.5)
        .fallback("0.1")
        .doc("Relative step of its finite-difference sensitivity.");
    absorb.text("name").doc("Label in the report (default: the key's last part).");
    replicates.text("key").required().doc("Key path whose value tells them apart (a seed).");
    replicates.text_list("values").required().doc("Its values, one run each.");

    diagnosis.text("name").required().doc("Name (its default output folder out/NAME).");
    diagnosis.text("description").doc("One line about the diagnosis.");
    diagnosis.text("dataset").required().doc("The dataset folder, relative to this file.");
    diagnosis.text_list("set").doc(
        "The base model: overrides of every load case (e.g. a "
        "calibration's calibrated/parameters.yaml).");
    diagnosis.list("load_cases", diag_case).required().doc("Load cases to compare.");
    diagnosis.text_list("features")
        .doc("Quantities to compare (default: every one the dataset gives).");
    diagnosis.list("absorb", absorb)
        .doc(
            "Base parameters a recalibration may move (default: the five bond parameters Sn, St, "
            "R_B, σc, τc).");
    diagnosis.text_list("effects").doc("Candidate effects (default: the whole library).");
    diagnosis.map("replicates", replicates).doc("Repeats of every model run.");
    diagnosis.number("significance", none)
        .above(0)
        .below(1)
        .fallback("0.05")
        .doc("α of the table's flags, the effects' tests and the verdict.");
    diagnosis.choice("control", {"benjamini_hochberg", "holm"})
        .fallback("benjamini_hochberg")
        .doc(
            "Multiple-comparison control of the table: false discovery rate, or Holm's "
            "family-wise error.");
    diagnosis.number("assumed_cv", none)
        .at_least(0)
        .below(1)
        .fallback("0")
        .doc(
            "Coefficient of variation assumed for values given without an SD (0: such values get "
            "no z and stay out of the attribution).");
    diagnosis.number("resolution", none)
        .at_least(0)
        .at_most(2)
        .fallback("0")
        .doc(
            "Particle-size factor k of the resolution run, in [0.5, 0.95] or [1.05, 2] (0: none): "
            "the base model is run once more with every particle's radius and contact radius × k "
            "(and so its wall, 2 r per ring), and each row's SE gains, as a known SD, the part of "
            "that change the base parameters cannot take up (theory §23.2).");
    diagnosis.choice("resolution_covariance", {"rank_one", "diagonal"})
        .fallback("rank_one")
        .doc(
            "How the resolution SDs enter every χ² over several rows: as one direction across "
            "the rows (rank_one: only the part of the gap along the particle size's change is "
            "discounted) or as independent SDs (diagonal: each row widened on its own).");
    diagnosis.text_list("signature_strengths")
        .fallback("[1]")
        .doc(
            "Multiples of each effect's reference strength its signature is run at, 1 first and "
            "rising, up to 4 (those above the effect's range are left out): [1] gives the linear "
            "signature; more give the quadratic through the origin that fits their shifts best, "
            "and each effect's strength is fitted along it (theory §23.3).");
    diagnosis.integer("confirm_effects")
        .at_least(0)
        .at_most(3)
        .fallback("1")
        .doc(
            "Top effects added to the model, each recalibrated with its strength (0: none; the "
            "recalibrated base model always runs).");
    diagnosis.integer("iterations")
        .at_least(0)
        .at_most(10)
        .fallback("2")
        .doc(
            "Trust-region Gauss–Newton steps of each recalibration after the first one from the "
            "signatures, each from the sensitivities run again at the best point (0: the first "
            "step alone); a step that does not lower χ² is solved again in a smaller radius, up "
            "to 3 times.");
    diagnosis.boolean("toe_compensation")
        .fallback("true")
        .doc(
            "Measure displacements from where each curve's initial line meets zero force, its "
            "toe replaced by that line (ASTM D638 appendix X1), in the data and the model alike.");
    diagnosis.text("signatures")
        .doc(
            "Folder of the signature runs, shared between diagnoses of one base model (default: "
            "signatures/ in the output).");
    diagnosis.integer("workers").at_least(0).at_most(256).fallback("0").doc(
        "Runs at once, one thread each (0: every core).");
  }
};

const DatasetSchemas& schemas() {
  static const DatasetSchemas kSchemas;
  return kSchemas;
}

}  // namespace

const config::Schema& dataset_schema() {
  return schemas().dataset;
}
const config::Schema& metadata_schema() {
  return schemas().metadata;
}
const config::Schema& diagnosis_schema() {
  return schemas().diagnosis;
}

}  // namespace stalk::diagnose
