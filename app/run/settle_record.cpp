#include "run/settle_record.h"

#include <algorithm>
#include <numeric>
#include <vector>

#include <fmt/format.h>

namespace oh {

EnergyHolders energyHolders(const Particles& p, double share)
{
    EnergyHolders h;
    std::vector<double> e(p.size());
    for (size_t i = 0; i < p.size(); ++i) e[i] = p.kineticEnergy(i);
    const double total = std::accumulate(e.begin(), e.end(), 0.0);
    if (!(total > 0.0)) return h;
    std::vector<size_t> order(p.size());
    std::iota(order.begin(), order.end(), size_t(0));
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return e[a] > e[b] || (e[a] == e[b] && a < b); });
    double held = 0.0;
    h.x_min_m = h.y_min_m = INFINITY;
    h.x_max_m = h.y_max_m = -INFINITY;
    for (const size_t i : order) {
        held += e[i];
        h.count += 1;
        h.x_min_m = std::min(h.x_min_m, p.pos[i].x()), h.x_max_m = std::max(h.x_max_m, p.pos[i].x());
        h.y_min_m = std::min(h.y_min_m, p.pos[i].y()), h.y_max_m = std::max(h.y_max_m, p.pos[i].y());
        if (held >= share * total) break;
    }
    return h;
}

std::string settlePhaseName(int32_t layer)
{
    return layer > 0 ? "settle layer " + std::to_string(layer) : layer == 0 ? "settle" : "final settle";
}

nlohmann::json settleRecordJson(const SettleRecord& r, double assumed_s)
{
    nlohmann::json j = {{"phase", settlePhaseName(r.layer)},
                        {"start_s", r.start_s},
                        {"simulated_s", r.duration_s},
                        {"forecast_assumed_s", assumed_s},
                        {"settled", r.settled != 0},
                        {"kinetic_energy_per_particle_j_m", r.kinetic_energy_per_particle_j_m}};
    if (!r.settled && r.left.count > 0)
        j["energy_left_in"] = {{"share", kHeldEnergyShare},
                               {"particles", r.left.count},
                               {"x_m", {r.left.x_min_m, r.left.x_max_m}},
                               {"y_m", {r.left.y_min_m, r.left.y_max_m}}};
    return j;
}

std::string unsettledMessage(const SettleRecord& r, double criterion_j_m)
{
    std::string where = "nothing moves";
    if (r.left.count > 0)
        where = fmt::format("{:.0f} % of it in {} particle{}, x {:.4g} to {:.4g} m, y {:.4g} to {:.4g} m", 100 * kHeldEnergyShare,
                            r.left.count, r.left.count == 1 ? "" : "s", r.left.x_min_m, r.left.x_max_m, r.left.y_min_m,
                            r.left.y_max_m);
    return fmt::format("{} not settled at settle_max ({:.4g} s, t = {:.4f} s): kinetic energy {:.3g} J/m per particle "
                       "against the criterion's {:.3g}; {}",
                       settlePhaseName(r.layer), r.duration_s, r.start_s + r.duration_s, r.kinetic_energy_per_particle_j_m,
                       criterion_j_m, where);
}

} // namespace oh
