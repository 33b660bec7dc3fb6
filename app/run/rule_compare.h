#pragma once
// The class rules' static dry-bulk pressure (app/rules/dry_bulk.h) beside the DEM's, plate by
// plate, for a hold or a box at the end of a run: summary.json's `rule` blocks and the rule line
// of pressure.png.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenario/scenario.h"
#include "wall_sensors.h"
#include "world.h"

namespace oh {

struct PlateRule {
    double alpha_deg = NAN;       ///< the plate to the horizontal, on the cargo's side
    double k_c = NAN;
    double surface_m = NAN;       ///< z_C: the cargo surface above the plate (height along -g)
    std::vector<double> rule_pa;  ///< per bin: rho g K_c (z_C - z) at the bin's centre
    int bins = 0;                 ///< bins whose centre lies below z_C: the means are over these
    double dem_mean_pa = NAN, rule_mean_pa = NAN, ratio = NAN;
    int max_ratio_bin = -1;       ///< the bin (of those, with rule > 0) where DEM / rule is largest
    double max_ratio = NAN;
    double rule_force_n_m = NAN;  ///< the static pressure integrated over the plate (N per metre of hold)
    double roll_force_n_m = NAN;  ///< with a roll load case: the inertial pressure P_BD, likewise
    std::vector<double> roll_pa;  ///< with a roll load case: P_BD at each bin's centre (0 above z_C)
};

/// The rule's roll load case for a hold moving harmonically: at its largest roll to port (-x),
/// `roll_rad` about `centre_m`, with the angular acceleration `accel_rad_s2` back toward upright
/// (theta omega^2 for one harmonic; the sums of theta_k and theta_k omega_k^2 for several, which
/// bound them), and the hold's sway and heave accelerations at their largest, in the sense that adds
/// to that load: toward starboard and upward (sums of A_k omega_k^2), as the rule adds its sway to
/// a_Y and its heave to a_Z (combination factors 1). The loads per unit mass it adds to upright
/// gravity's at a point x (container axes, y up): transverse -(g sin theta + alpha (y - y_R) + a_sway),
/// vertical alpha (x - x_R) - a_heave; the change of the vertical gravity g (1 - cos theta) is left
/// out, as the rule's a_Z has no such term.
struct RollLoadCase {
    double roll_rad = 0, accel_rad_s2 = 0;
    double sway_m_s2 = 0, heave_m_s2 = 0;
    Vec2 centre_m = Vec2::Zero();
    Vec2 load(double g_m_s2, const Vec2& x) const
    {
        return Vec2(-(g_m_s2 * std::sin(roll_rad) + accel_rad_s2 * (x.y() - centre_m.y()) + sway_m_s2),
                    accel_rad_s2 * (x.x() - centre_m.x()) - heave_m_s2);
    }
};

/// The load case of a scenario's harmonic motion (none without [motion], or for a motion CSV).
std::optional<RollLoadCase> rollLoadCase(const MotionDef& m);

struct RuleComparison {
    double surface_m = NAN;          ///< the cargo's mean surface, across its whole breadth
    double bulk_density_kg_m3 = NAN; ///< rho: the cargo's mass over the section's area below surface_m
    double repose_angle_deg = NAN;
    std::vector<PlateRule> plates;   ///< one per wall, in the World's order
    std::optional<RollLoadCase> roll;
    double centre_across_m = NAN;    ///< y_G of the inertial pressure: the cargo's centre of mass, x
};

/// For containers of type hold and box (none otherwise, or without gravity or particles).
/// rho is the settled packing's: the cargo's mass over the section's area below its mean surface
/// (the mean over columns one largest diameter wide of the highest particle top; heights along
/// -g) and the sensors' thickness, so that rho g (z_C - z) integrates to the cargo's weight.
std::optional<RuleComparison> compareWithRule(const ScenarioDef& sc, const World& w, const WallSensors& s);

/// A wall's `rule` block: alpha, K_c, z_C, the means over the bins below the surface, their
/// ratio and the bin of the largest ratio.
nlohmann::json plateRuleJson(const PlateRule& p, const WallProfile& profile);

/// results.rule: the basis (the rule cited, psi, rho and how it was measured).
nlohmann::json ruleBasisJson(const RuleComparison& r);

} // namespace oh
