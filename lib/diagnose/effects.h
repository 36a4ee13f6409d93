// The library of candidate effects of the gap diagnosis (docs/theory.md §23): physics the base
// model leaves out, each a switch with a strength s on top of the base model — s = 0 is the
// base model exactly (no override at all). An effect is either a set of overrides of the load
// case and its specimen, computed from the base model's resolved specimen, or a transform of
// the simulated curve (fixture compliance).
//
//   bast_core_stiffness  bast–bast Sn, St × (1 + s); core–core Sn, St ÷ (1 + s)   (s > −1)
//   bast_core_strength   bast–bast σc, τc × (1 + s); core–core σc, τc ÷ (1 + s)   (s > −1)
//   weak_interface       bast–core Sn, St, σc, τc × (1 − s)                        (0 ≤ s < 1)
//   node_at_load         the first node's centre z_n → z_n + s (z_L − z_n), z_L the loading
//                        point (the middle for a test without one)                (0 ≤ s ≤ 1)
//   bond_damping         ζ → ζ₀ + s (bond dashpots: the rate dependence of the bonds)   (s ≥ 0)
//   strength_scatter     Weibull scatter of σc, τc with coefficient of variation s:
//                        m from s² = Γ(1 + 2/m)/Γ(1 + 1/m)² − 1                  (0 ≤ s ≤ 1)
//   ellipticity          circle D → ellipse D_y = D (1 − s) along the load, D_x = D/(1 − s)
//                        (the same area)                                          (|s| < 0.5)
//   taper                end_scale e₀ → e₀ (1 − s)                                 (|s| < 0.5)
//   anisotropy           the axial-over-transverse ratios of Sn, St and of σc, τc × (1 + s)
//                        (specimen bonds.anisotropy)                             (s > −1)
//   moisture             the bonds follow the load case's measured moisture content: Sn, St,
//                        σc, τc × exp(−(k₀ + s) · 100 (MC_c − MC_ref)), MC_c the case's
//                        mean, MC_ref the calibration cases' (specimen moisture)  (|s| ≤ 0.5)
//   fixture_compliance   δ → δ + c F with c = s µm/N: a machine and fixture in series with
//                        the specimen, the same c in every test (a stiff test feels it
//                        most); the curve ends at the load case's stop displacement (s ≥ 0)
// Each has a reference strength, the step of its finite-difference signature.
#pragma once

#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "specimen/specimen_spec.h"

namespace stalk::diagnose {

enum class EffectKind { overrides, curve_transform };

struct EffectInfo {
  const char* name;
  const char* description;
  double reference;        ///< the signature's strength step
  double lowest, highest;  ///< the physical range of s
  EffectKind kind = EffectKind::overrides;
};

/// Every effect of the library, in a fixed order.
const std::vector<EffectInfo>& effect_library();
/// An effect by name, or nullptr.
const EffectInfo* find_effect(const std::string& name);

/// What an effect needs to know of the base model of one load case.
struct BaseModel {
  const specimen::SpecimenSpec* spec = nullptr;
  double loading_point = 0.0;  ///< z of the loading point in the specimen (m)
  double bond_damping = 0.0;   ///< ζ₀
  /// The load case's mean measured moisture content and the calibration cases' (wet basis);
  /// NaN where a specimen of those cases has none.
  double moisture = std::numeric_limits<double>::quiet_NaN();
  double reference_moisture = std::numeric_limits<double>::quiet_NaN();
};

/// The overrides (as --set, with their "specimen." prefix) that put effect `e` at strength s on
/// the base model; empty for s = 0 or a curve transform; nullopt when the effect does not
/// apply to this specimen (no node, one layer, no bast–core family), with the reason in `why`.
std::optional<std::vector<std::string>> effect_overrides(const EffectInfo& e, double s,
                                                         const BaseModel& base, std::string& why);

/// The compliance (m/N) of fixture_compliance at strength s (µm/N).
inline constexpr double kComplianceUnit = 1e-6;

/// The curve a machine records through something in series with the specimen that adds
/// extra(F) to its displacement: δ' = δ + extra(F). Where the force falls faster than extra
/// grows, the specimen springs back at a standing machine displacement: rows whose δ' does not
/// pass the last kept one are dropped.
void series_curve(const std::vector<double>& displacement, const std::vector<double>& force,
                  const std::function<double(double)>& extra, std::vector<double>& out_displacement,
                  std::vector<double>& out_force);

/// The curve the machine records through a compliance c ≥ 0 (fixture_compliance): δ' = δ + c F.
/// Where the force falls faster than 1/c per metre the specimen springs back at a standing
/// machine displacement: rows whose δ' does not pass the last kept one are dropped.
void compliant_curve(const std::vector<double>& displacement, const std::vector<double>& force,
                     double compliance, std::vector<double>& out_displacement,
                     std::vector<double>& out_force);

/// The Weibull modulus whose coefficient of variation is cv (0 < cv ≤ 1).
double weibull_modulus_for_cv(double cv);

}  // namespace stalk::diagnose
