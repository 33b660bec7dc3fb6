#pragma once
// Each settle phase as it ended (Runner::settlePhaseOver): its simulated length beside the
// forecast's assumption and, where settle_max ended it, where the kinetic energy was left. A run
// that takes twice its forecast then says which phase ran long and why: a column of discs
// toppling slowly, a particle rattling in a pocket (README, "Run-time forecast against the run").
#include <cmath>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "particles.h"

namespace oh {

/// The share of the kinetic energy whose holders an unsettled phase names.
constexpr double kHeldEnergyShare = 0.9;

/// The fewest particles that hold a share of the kinetic energy (the most energetic first, ties
/// by index) and the bounds of their centres, m; count 0 and NaN bounds when nothing moves.
struct EnergyHolders {
    int32_t count = 0;
    int32_t unused = 0;  ///< padding, written as zero: the record is saved as raw bytes
    double x_min_m = NAN, x_max_m = NAN, y_min_m = NAN, y_max_m = NAN;
};

EnergyHolders energyHolders(const Particles& p, double share);

/// One settle phase. Plain data: the checkpoint keeps the list as it is.
struct SettleRecord {
    int32_t layer = 0;     ///< the fill's layer 1, 2, ...; 0 a fill's one settle (lattice, pour); -1 the final settle
    int32_t settled = 0;   ///< 1: the criterion ended it; 0: settle_max did
    double start_s = 0;    ///< simulated
    double duration_s = 0; ///< simulated
    double kinetic_energy_per_particle_j_m = 0;  ///< at its end
    EnergyHolders left;    ///< filled only where settle_max ended it
};

/// "settle layer 3", "settle" or "final settle": the names `orehold check` gives its phases.
std::string settlePhaseName(int32_t layer);

/// The record for summary.json's timings.settle; assumed_s is the forecast's length of a phase.
nlohmann::json settleRecordJson(const SettleRecord& r, double assumed_s);

/// The line a run prints when settle_max ends a phase.
std::string unsettledMessage(const SettleRecord& r, double criterion_j_m);

} // namespace oh
