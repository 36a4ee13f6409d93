// Declarations of every key of a calibration file (`stalk calibrate`).
#include "calibrate/calibration_schema.h"

namespace stalk::calibrate {
namespace {

using base::dim::none;

struct CalibrationSchemas {
  config::Schema target{"target", "One quantity to meet: a derived result, or measured curves."};
  config::Schema load_case{"calibration load case", "A load case and its targets."};
  config::Schema factor{"calibration factor", "A parameter the calibration may move."};
  config::Schema screening{"screening", "Stage 1: the Plackett–Burman screening of every factor."};
  config::Schema ascent{"ascent", "Stage 2: the steepest-ascent path of the significant factors."};
  config::Schema ccd{"ccd", "Stage 3: the central composite design around the best step."};
  config::Schema optimise{"optimise", "Stage 4: the optimum of the fitted surfaces."};
  config::Schema replicates{"confirmation replicates", "Repeats of the confirmation run."};
  config::Schema confirm{"confirm", "Stage 5: the run at the optimum."};
  config::Schema root{"calibration", "A calibration file for `stalk calibrate`."};

  CalibrationSchemas() {
    target.text("result").doc(
        "A derived result of the load case, as the study table names it: `peak_force`, "
        "`initial_stiffness`, `bend.youngs_modulus`, `shear.strength`, ...");
    target.text("value").doc(
        "The measured value of `result`, with its unit (`220.57 N`, `26 MPa`).");
    target.text_list("curve").doc(
        "Instead of `result`: CSV files of measured replicates, each with `displacement` and "
        "`force` columns (a header row), relative to this file.");
    target.text("displacement_unit").doc("`curve`: the unit of the displacement column (`mm`).");
    target.text("force_unit").doc("`curve`: the unit of the force column (`N`).");
    target.integer("stations")
        .at_least(1)
        .at_most(50)
        .fallback("5")
        .doc(
            "`curve`: the curve is met at this many displacements, evenly spaced up to the "
            "shortest replicate's end.");
    target.number("weight", none)
        .at_least(0)
        .fallback("1")
        .doc("Weight of the target in the objective (a curve's is shared by its stations).");
    load_case.text("case").required().doc(
        "Built-in load case (`shear`, `bend`, ...) or a load-case file relative to this file.");
    load_case.text_list("set").doc("Overrides of this load case only, as --set KEY=VALUE.");
    load_case.list("targets", target).required().doc("What the model must meet in it.");
    factor.text("name").doc("Short label in the report (default: the letter A, B, ...).");
    factor.text("key").required().doc(
        "Key path, as --set takes it: into the load cases, `specimen.` into their specimens, "
        "`interactions.A.B.` into the interaction pairs.");
    factor.text("low").required().doc("The screening's level −1, with its unit.");
    factor.text("high").required().doc("The screening's level +1, in the unit of `low`.");
    factor.text("fixed").doc(
        "Value kept when the screening finds the factor not significant (default: the centre).");
    screening.boolean("skip").fallback("false").doc(
        "Carry every factor on to the ascent (no screening runs).");
    screening.integer("runs").at_least(0).fallback("0").doc(
        "Plackett–Burman runs: 12, 20 or 24; 0: the smallest that fits the factors.");
    screening.integer("centre_points")
        .at_least(0)
        .fallback("0")
        .doc("Runs at the centre added to the screening.");
    screening.number("significance", none)
        .above(0)
        .below(1)
        .fallback("0.05")
        .doc("α: a factor is significant for a response when its p < α.");
    screening.choice("method", {"auto", "anova", "lenth"})
        .fallback("auto")
        .doc(
            "The effects' test: the fit's residual (anova), Lenth's pseudo standard error "
            "(lenth), or anova when the residual has 3 or more degrees of freedom (auto).");
    screening.integer("keep_min")
        .at_least(1)
        .fallback("1")
        .doc(
            "At least this many factors go on (the next largest effects when fewer are "
            "significant).");
    screening.integer("keep_max")
        .at_least(1)
        .at_most(6)
        .fallback("4")
        .doc("At most this many factors go on (the largest effects).");
    ascent.boolean("skip").fallback("false").doc(
        "Centre the central composite design on the screening's centre (no path).");
    ascent.number("step", none)
        .above(0)
        .fallback("0.5")
        .doc("Coded units the leading factor moves per step (the others in proportion).");
    ascent.integer("steps").at_least(1).at_most(40).fallback("6").doc(
        "Points on the path after its start.");
    ccd.choice("kind", {"circumscribed", "inscribed", "face_centred"})
        .fallback("circumscribed")
        .doc("Where the axial points lie.");
    ccd.choice("alpha", {"rotatable", "spherical", "face"})
        .fallback("rotatable")
        .doc("The axial distance rule.");
    ccd.integer("centre_points").at_least(1).fallback("3").doc("Runs at the centre.");
    ccd.number("min_half_range", none)
        .above(0)
        .at_most(1)
        .fallback("0.1")
        .doc(
            "The design's ±1 are the best step ± one step of the path, and at least this "
            "fraction of the screening's half-range.");
    ccd.integer("rounds").at_least(1).at_most(5).fallback("1").doc(
        "Designs in sequence: each after the first is centred on the optimum before it.");
    ccd.number("shrink", none)
        .above(0)
        .below(1)
        .fallback("0.5")
        .doc("A later round's half-ranges, as a fraction of the round before's.");
    optimise.choice("region", {"cube", "axial"})
        .fallback("cube")
        .doc("Search within the factorial cube (±1) or out to the axial points (±α).");
    replicates.text("key").doc("Key path whose value tells the replicates apart (a seed).");
    replicates.text_list("values").doc("Its values, one run each.");
    confirm.map("replicates", replicates).doc("Repeat the confirmation run.");
    root.text("name").required().doc("Name (its default output folder out/NAME).");
    root.text("description").doc("One line about the calibration.");
    root.list("load_cases", load_case).required().doc("Load cases and their targets.");
    root.list("factors", factor).required().doc("The parameters to calibrate.");
    root.map("screening", screening).doc("Stage 1.");
    root.map("ascent", ascent).doc("Stage 2.");
    root.map("ccd", ccd).doc("Stage 3.");
    root.map("optimise", optimise).doc("Stage 4.");
    root.map("confirm", confirm).doc("Stage 5.");
    root.integer("workers").at_least(0).at_most(256).fallback("0").doc(
        "Runs at once, one thread each (0: every core).");
  }
};

}  // namespace

const config::Schema& calibration_schema() {
  static const CalibrationSchemas kSchemas;
  return kSchemas.root;
}

}  // namespace stalk::calibrate
