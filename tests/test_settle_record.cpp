// Where a settle phase that settle_max ended left its kinetic energy (run/settle_record.h):
// closed forms on hand-made particles, and the record and message a run writes from it.
#include <doctest/doctest.h>

#include <cmath>

#include "run/settle_record.h"

using namespace oh;

namespace {

/// n discs at rest, particle i at (i, i / 2) m: radius 1 m and density 1/pi kg/m^3, so 1 kg/m each.
Particles row(int n)
{
    Particles p;
    for (int i = 0; i < n; ++i) p.addDisc(Vec2(double(i), 0.5 * i), 1.0, 1.0 / M_PI);
    return p;
}

/// The holders' count and the bounds of their centres, m.
void checkHolders(const EnergyHolders& h, int count, double x_min, double x_max, double y_min, double y_max)
{
    CHECK(h.count == count);
    CHECK(h.x_min_m == x_min);
    CHECK(h.x_max_m == x_max);
    CHECK(h.y_min_m == y_min);
    CHECK(h.y_max_m == y_max);
}

} // namespace

TEST_CASE("energy holders: nothing moving names nobody")
{
    const EnergyHolders h = energyHolders(row(5), 0.9);
    CHECK(h.count == 0);
    CHECK(std::isnan(h.x_min_m));
    CHECK(std::isnan(h.y_max_m));
}

TEST_CASE("energy holders: the fewest particles holding the share, the most energetic first")
{
    Particles p = row(10);
    REQUIRE(p.mass[0] == doctest::Approx(1.0));
    // Particle 7 moves at 2 m/s (2 J/m); particle 2 spins with a third of that (inertia m r^2 / 2 = 0.5).
    p.vel[7] = Vec2(0.0, -2.0);
    p.omega[2] = std::sqrt(4.0 * (2.0 / 3.0));
    CHECK(p.kineticEnergy(7) == doctest::Approx(2.0).epsilon(1e-12));
    CHECK(p.kineticEnergy(2) == doctest::Approx(2.0 / 3.0).epsilon(1e-12));
    // 2 of 2.667 J/m is 75 %: a 70 % share is particle 7's alone, 90 % takes both.
    checkHolders(energyHolders(p, 0.7), 1, 7.0, 7.0, 3.5, 3.5);
    checkHolders(energyHolders(p, 0.9), 2, 2.0, 7.0, 1.0, 3.5);
    // The whole of it: the particles at rest add nothing, so none of them is named.
    CHECK(energyHolders(p, 1.0).count == 2);
}

TEST_CASE("energy holders: their bounds span every one of them, not the last taken")
{
    Particles p = row(10);
    p.vel[1] = Vec2(std::sqrt(6.0), 0.0);  // 3 J/m
    p.vel[5] = Vec2(0.0, 2.0);             // 2 J/m
    p.vel[8] = Vec2(std::sqrt(2.0), 0.0);  // 1 J/m, taken last
    checkHolders(energyHolders(p, 1.0), 3, 1.0, 8.0, 0.5, 4.0);
}

TEST_CASE("energy holders: of two equal energies, the lower index")
{
    Particles p = row(6);
    p.vel[4] = Vec2(1.0, 0.0);
    p.vel[1] = Vec2(0.0, 1.0);
    const EnergyHolders h = energyHolders(p, 0.5);
    CHECK(h.count == 1);
    CHECK(h.x_min_m == 1.0);
}

TEST_CASE("a settle record: its phase's name, the forecast's assumption and where the energy was left")
{
    CHECK(settlePhaseName(3) == "settle layer 3");
    CHECK(settlePhaseName(0) == "settle");
    CHECK(settlePhaseName(-1) == "final settle");
    SettleRecord r;
    r.layer = 3;
    r.settled = 1;
    r.start_s = 1.5;
    r.duration_s = 0.25;
    r.kinetic_energy_per_particle_j_m = 4e-10;
    const nlohmann::json settled = settleRecordJson(r, 0.5);
    CHECK(settled["phase"] == "settle layer 3");
    CHECK(settled["settled"] == true);
    CHECK(settled["simulated_s"] == 0.25);
    CHECK(settled["forecast_assumed_s"] == 0.5);
    CHECK(!settled.contains("energy_left_in"));
    r.settled = 0;
    r.duration_s = 2.0;
    r.kinetic_energy_per_particle_j_m = 5e-9;
    r.left = EnergyHolders{6, 0, 0.148, 0.152, 0.160, 0.187};
    const nlohmann::json open = settleRecordJson(r, 0.5);
    CHECK(open["settled"] == false);
    CHECK(open["energy_left_in"]["particles"] == 6);
    CHECK(open["energy_left_in"]["share"] == kHeldEnergyShare);
    CHECK(open["energy_left_in"]["x_m"] == nlohmann::json({0.148, 0.152}));
    CHECK(open["energy_left_in"]["y_m"] == nlohmann::json({0.160, 0.187}));
    CHECK(unsettledMessage(r, 1e-9) ==
          "settle layer 3 not settled at settle_max (2 s, t = 3.5000 s): kinetic energy 5e-09 J/m per particle against "
          "the criterion's 1e-09; 90 % of it in 6 particles, x 0.148 to 0.152 m, y 0.16 to 0.187 m");
}
