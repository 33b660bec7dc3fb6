#pragma once
// The cargo as loaded: its surface profile (the highest particle top in bins across the hold),
// the angle of each side of the peak (a least-squares line, as a poured pile's angle is read),
// and its mass per metre and centre of mass. After the fill and at the end of a run.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "particles.h"

namespace oh {

/// Share of each side's extent left out at each end of its fit: the toe (or the wall) and the
/// rounded crest, as for the heap fits of derived.h.
constexpr double kSideTrim = 0.15;

struct SurfaceProfile {
    double x0_m = 0, bin_m = 0;
    std::vector<double> top_m;  ///< per bin from x0; -inf where no particle lies
};

/// Plain data: the runner's checkpoint keeps the one taken after the fill.
struct CargoShape {
    double mass_kg_m = 0;
    double com_x_m = NAN, com_y_m = NAN;
    double peak_x_m = NAN, peak_top_m = NAN;
    /// Each side's angle to the horizontal, > 0 when it rises towards the peak; NaN for a side
    /// of fewer than 3 bins.
    double angle_left_deg = NAN, angle_right_deg = NAN;
    int32_t points_left = 0, points_right = 0;  ///< bins in each side's fit
    double bin_m = NAN;
};

/// Bins of width bin_m (the last one narrower) from x0 to x1, for particles at `pos` (in whatever
/// frame the caller holds them).
SurfaceProfile surfaceProfile(const std::vector<Vec2>& pos, const std::vector<double>& radius, double x0_m, double x1_m,
                              double bin_m);
/// The same for the particles where they are.
SurfaceProfile surfaceProfile(const Particles& p, double x0_m, double x1_m, double bin_m);

CargoShape cargoShape(const Particles& p, const SurfaceProfile& profile);

nlohmann::json cargoJson(const CargoShape& c);

/// The cargo in the hold's own axes, at one instant of a motion (series.csv): its centre of mass,
/// and the angle of its whole surface to the hold's horizontal, a least-squares line through the
/// profile's bins (kSideTrim of its extent left out at each end), > 0 rising towards +x.
struct CargoInHold {
    double com_x_m = NAN, com_y_m = NAN;
    double surface_angle_deg = NAN;  ///< NaN with fewer than 3 bins
};

/// `pos`: the particles' positions taken to the hold's axes; bins of bin_m from x0 to x1.
CargoInHold cargoInHold(const std::vector<Vec2>& pos, const std::vector<double>& radius,
                        const std::vector<double>& mass, double x0_m, double x1_m, double bin_m);

/// Rows "state,x_m,top_m" for the bins holding particles (x: the bin's centre).
std::string surfaceCsvRows(const std::string& state, const SurfaceProfile& profile);

} // namespace oh
