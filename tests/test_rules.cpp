// The class rules' dry-bulk pressure (IACS CSR Pt 1 Ch 4 Sec 6 [2], app/rules/dry_bulk.h) against
// hand-computed values in each angle range, and the plate-by-plate comparison a run writes.
#include <doctest/doctest.h>

#include <cmath>
#include <fmt/format.h>

#include "output_scene.h"
#include "rules/dry_bulk.h"
#include "run/rule_compare.h"
#include "run/run_figures.h"

using namespace oh;

namespace {
constexpr double kDeg = M_PI / 180.0;
}

TEST_CASE("K_c in each angle range of the rule, by hand")
{
    const double psi = 30 * kDeg;  // 1 - sin psi = 0.5
    // a <= 90: cos^2 a + 0.5 sin^2 a.  0 deg: 1.  45 deg: 0.5 + 0.25 = 0.75.  90 deg: 0.5.
    CHECK(ruleKc(0, psi) == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(ruleKc(45 * kDeg, psi) == doctest::Approx(0.75).epsilon(1e-12));
    CHECK(ruleKc(90 * kDeg, psi) == doctest::Approx(0.5).epsilon(1e-12));
    // 90 < a <= 120: 0.5 sin^2 a.  100 deg: 0.5 x 0.9698463 = 0.4849232.  120 deg: 0.5 x 0.75.
    CHECK(ruleKc(100 * kDeg, psi) == doctest::Approx(0.4849232).epsilon(1e-6));
    CHECK(ruleKc(120 * kDeg, psi) == doctest::Approx(0.375).epsilon(1e-12));
    // a > 120: 0.75 x 0.5 x (1 - (a - 120) / (60 - 30)).  135 deg: 0.375 x 0.5 = 0.1875.
    // 150 deg = 180 - psi and beyond: 0.
    CHECK(ruleKc(135 * kDeg, psi) == doctest::Approx(0.1875).epsilon(1e-12));
    CHECK(ruleKc(150 * kDeg, psi) == 0.0);
    CHECK(ruleKc(170 * kDeg, psi) == 0.0);
    // psi = 35 deg, a = 135: 0.75 (1 - 0.5735764) (1 - 15 / 25) = 0.1279271.
    CHECK(ruleKc(135 * kDeg, 35 * kDeg) == doctest::Approx(0.1279271).epsilon(1e-6));
    // Continuous at the range ends (within the step of the angle).
    CHECK(ruleKc(120 * kDeg + 1e-9, psi) == doctest::Approx(ruleKc(120 * kDeg, psi)).epsilon(1e-6));
    CHECK(ruleKc(90 * kDeg + 1e-9, psi) == doctest::Approx(ruleKc(90 * kDeg, psi)).epsilon(1e-6));
}

TEST_CASE("static and inertial rule pressures, by hand")
{
    // rho = 2500 kg/m3, g = 9.81, K_c = 0.75 (45 deg, psi 30), 2 m below the surface:
    // 2500 x 9.81 x 0.75 x 2 = 36787.5 Pa; nothing above the surface.
    CHECK(ruleStaticPa(2500, 9.81, 0.75, 5.0, 3.0) == doctest::Approx(36787.5).epsilon(1e-12));
    CHECK(ruleStaticPa(2500, 9.81, 0.75, 5.0, 5.5) == 0.0);
    // a_y = 2, y_G - y = 3, a_z = 1.5, K_c = 0.75, z_C - z = 2:
    // 2500 (0.25 x 2 x 3 + 0.75 x 1.5 x 2) = 2500 (1.5 + 2.25) = 9375 Pa.
    CHECK(ruleInertialPa(2500, 0.75, 2.0, 1.5, 1.0, -2.0, 5.0, 3.0) == doctest::Approx(9375.0).epsilon(1e-12));
    // f_b = 0.8, f_dc = 0.5: 0.8 x 2500 (1.5 + 0.5 x 2.25) = 5250 Pa.
    CHECK(ruleInertialPa(2500, 0.75, 2.0, 1.5, 1.0, -2.0, 5.0, 3.0, {0.8, 0.5}) == doctest::Approx(5250.0).epsilon(1e-12));
    CHECK(ruleInertialPa(2500, 0.75, 2.0, 1.5, 1.0, -2.0, 5.0, 5.1) == 0.0);
}

TEST_CASE("a plate's alpha is taken on the cargo's side")
{
    const Vec2 up(0, 1), cargo(0, 1);
    CHECK(plateAlpha(Vec2(-1, 0), Vec2(1, 0), cargo, up) == doctest::Approx(0.0));                 // floor
    CHECK(plateAlpha(Vec2(1, 0), Vec2(-1, 0), cargo, up) == doctest::Approx(0.0));                 // either direction
    CHECK(plateAlpha(Vec2(2, 0), Vec2(2, 3), cargo, up) / kDeg == doctest::Approx(90.0));          // side
    CHECK(plateAlpha(Vec2(-1, 2), Vec2(1, 2), cargo, up) / kDeg == doctest::Approx(180.0));        // deck above
    CHECK(plateAlpha(Vec2(1, 0), Vec2(2, 1), cargo, up) / kDeg == doctest::Approx(45.0));          // hopper
    CHECK(plateAlpha(Vec2(2, 1.5), Vec2(1, 2.5), cargo, up) / kDeg == doctest::Approx(135.0));     // topside
    // Turned gravity: the floor of a hold heeled 30 deg is at 30 deg to the new horizontal.
    CHECK(plateAlpha(Vec2(-1, 0), Vec2(1, 0), cargo, Vec2(std::sin(30 * kDeg), std::cos(30 * kDeg))) / kDeg ==
          doctest::Approx(30.0));
}

TEST_CASE("rule beside DEM in a box: rho g (z_C - z) on the floor, K_c = 1 - sin psi on the sides")
{
    // 20 x 20 discs of 2.5 mm on a square lattice, touching, in an open 0.1 m box, a few steps on.
    Particles p;
    for (int i = 0; i < 20; ++i)
        for (int j = 0; j < 20; ++j) p.addDisc(Vec2(2.5e-3 + 5e-3 * i, 2.5e-3 + 5e-3 * j), 2.5e-3, 3000);
    World w(WorldDef{}, std::move(p), boxWalls(0.1, 0.2, false));
    w.advanceTo(2e-3);
    WallSensors s(w, WallSensorDef{});
    s.reset(w.time());
    s.observe(w);
    ScenarioDef sc;
    sc.container.width_m = 0.1;
    sc.sizes.r_min_m = sc.sizes.r_max_m = 2.5e-3;
    sc.sizes.classes = 1;
    sc.rules.repose_angle_rad = 30 * kDeg;
    const std::optional<RuleComparison> r = compareWithRule(sc, w, s);
    REQUIRE(r);
    REQUIRE(r->plates.size() == 3);
    // The surface: the top row's tops, 0.1 m. rho: 400 discs of pi (2.5 mm)^2 x 3000 kg/m3 over
    // the 0.1 x 0.1 m below it, 3000 pi / 4 = 2356.2 kg/m3 (a square lattice's fraction).
    const double rho = r->bulk_density_kg_m3, g = w.gravity().norm();
    CHECK(r->surface_m == doctest::Approx(0.1).epsilon(1e-3));
    CHECK(rho == doctest::Approx(3000 * M_PI / 4).epsilon(1e-3));
    for (size_t k = 0; k < 3; ++k) {
        const PlateRule& pr = r->plates[k];
        const WallProfile prof = s.profile(int(k), w.time());
        const bool floor = w.walls()[k].name == "bottom";
        INFO(w.walls()[k].name);
        CHECK(pr.alpha_deg == doctest::Approx(floor ? 0.0 : 90.0));
        CHECK(pr.k_c == doctest::Approx(floor ? 1.0 : 0.5));
        CHECK(pr.surface_m == doctest::Approx(0.1).epsilon(1e-3)); // the top row's tops
        double dem = 0, rule = 0;
        int bins = 0;
        for (size_t b = 0; b < prof.centre_m.size(); ++b) {
            // Walls start at y = 0: a side wall's bin is at z = its centre, the floor's at z = 0.
            const double z = floor ? 0.0 : prof.centre_m[b];
            CHECK(pr.rule_pa[b] == doctest::Approx(rho * g * (floor ? 1.0 : 0.5) * std::max(0.0, pr.surface_m - z)));
            if (z < pr.surface_m) dem += prof.normal_pa[b], rule += pr.rule_pa[b], ++bins;
        }
        CHECK(pr.bins == bins);
        CHECK(pr.bins == (floor ? 20 : 10)); // the floor's 20 bins; 10 of a side's 20 below 0.1 m
        if (floor) CHECK(dem > 0); // the lattice's weight; on its square cells nothing pushes sideways
        CHECK(pr.dem_mean_pa == doctest::Approx(dem / bins));
        CHECK(pr.rule_mean_pa == doctest::Approx(rule / bins));
        CHECK(pr.ratio == doctest::Approx(dem / rule));
        REQUIRE(pr.max_ratio_bin >= 0);
        for (size_t b = 0; b < prof.centre_m.size(); ++b)
            if (pr.rule_pa[b] > 0) CHECK(prof.normal_pa[b] / pr.rule_pa[b] <= pr.max_ratio);
        const size_t m = size_t(pr.max_ratio_bin);
        CHECK(pr.max_ratio == doctest::Approx(prof.normal_pa[m] / pr.rule_pa[m]));
        // The static pressure over the plate: rho g z_C x 0.1 m on the floor, rho g 0.5 z_C^2 / 2 on a side.
        const double z_c = pr.surface_m;
        CHECK(pr.rule_force_n_m == doctest::Approx(floor ? rho * g * z_c * 0.1 : rho * g * 0.25 * z_c * z_c).epsilon(1e-9));
        CHECK(std::isnan(pr.roll_force_n_m)); // no [motion]: no roll load case
    }
    SUBCASE("the roll load case's inertial pressure over the plates, by hand")
    {
        // Roll 15 deg at 1 s about the floor's centre (0.05, 0): alpha = theta (2 pi)^2. On the left
        // (port) wall, x - x_G = -0.05: 0.25 (g sin theta + alpha z) 0.05 integrated over z in
        // [0, z_C] plus K_c alpha 0.05 (z_C - z): rho (0.0125 (g sin theta z_C + alpha z_C^2 / 2)
        // + 0.025 alpha z_C^2 / 2); the right wall the opposite; the floor 0 (odd in x - x_G).
        sc.motion.active = true;
        sc.motion.centre_m = Vec2(0.05, 0.0);
        const double theta = 15 * kDeg, alpha = theta * 4 * M_PI * M_PI;
        sc.motion.roll = {Harmonic{theta, 1.0, 0.0}};
        const std::optional<RuleComparison> rr = compareWithRule(sc, w, s);
        REQUIRE(rr);
        REQUIRE(rr->roll);
        CHECK(rr->roll->accel_rad_s2 == doctest::Approx(alpha));
        const double z_c = rr->plates[1].surface_m, x_g = rr->centre_across_m;
        CHECK(x_g == doctest::Approx(0.05).epsilon(1e-6));
        const double left = rho * (0.25 * 0.05 * (g * std::sin(theta) * z_c + alpha * z_c * z_c / 2)
                                   + 0.5 * alpha * 0.05 * z_c * z_c / 2);
        for (size_t k = 0; k < 3; ++k) {
            INFO(w.walls()[k].name);
            const std::string& name = w.walls()[k].name;
            const double want = name == "left" ? left : name == "right" ? -left : 0.0;
            CHECK(rr->plates[k].roll_force_n_m == doctest::Approx(want).epsilon(1e-3).scale(left));
            // Bin by bin, at the bin's centre (x, z): rho (0.25 (g sin theta + alpha z) (x_G - x) + K_c alpha
            // (0.05 - x) (z_C - z)) below z_C, 0 above (the integral above: the left wall, x = 0).
            const WallProfile prof = s.profile(int(k), w.time());
            REQUIRE(rr->plates[k].roll_pa.size() == prof.centre_m.size());
            const WallDef& wd = w.walls()[k];
            for (size_t b = 0; b < prof.centre_m.size(); ++b) {
                const Vec2 c = wd.p0 + prof.centre_m[b] * (wd.p1 - wd.p0).normalized();
                const double x = c.x(), z = c.y(), k_c = rr->plates[k].k_c;
                const double at = z >= z_c ? 0.0
                                           : rho * (0.25 * (g * std::sin(theta) + alpha * z) * (x_g - x) +
                                                    k_c * alpha * (0.05 - x) * (z_c - z));
                CHECK(rr->plates[k].roll_pa[b] == doctest::Approx(at).epsilon(1e-9).scale(left));
            }
        }
    }
    SUBCASE("heave alone: every plate's inertial force is its static force times a / g")
    {
        // a_Z = a everywhere, a_Y = 0: P_BD = rho K_c a (z_C - z) = (a / g) P_BS.
        sc.motion.active = true;
        sc.motion.heave = {Harmonic{0.02, 2.0, 0.3}, Harmonic{0.01, 1.0, 0.0}};
        const double a = 0.02 * M_PI * M_PI + 0.01 * 4 * M_PI * M_PI;
        const std::optional<RuleComparison> rr = compareWithRule(sc, w, s);
        REQUIRE(rr);
        REQUIRE(rr->roll);
        CHECK(rr->roll->heave_m_s2 == doctest::Approx(a));
        for (size_t k = 0; k < 3; ++k) {
            INFO(w.walls()[k].name);
            CHECK(rr->plates[k].roll_force_n_m == doctest::Approx(rr->plates[k].rule_force_n_m * a / g).epsilon(1e-9));
        }
    }
    SUBCASE("sway alone: the port wall pressed by rho 0.25 a (y_G - y) over its wetted height, the floor not at all")
    {
        sc.motion.active = true;
        sc.motion.sway = {Harmonic{0.05, 1.5, 0.0}};
        const double a = 0.05 * std::pow(2 * M_PI / 1.5, 2);
        const std::optional<RuleComparison> rr = compareWithRule(sc, w, s);
        REQUIRE(rr);
        const double left = rho * 0.25 * a * 0.05 * rr->plates[1].surface_m;
        for (size_t k = 0; k < 3; ++k) {
            const std::string& name = w.walls()[k].name;
            INFO(name);
            const double want = name == "left" ? left : name == "right" ? -left : 0.0;
            CHECK(rr->plates[k].roll_force_n_m == doctest::Approx(want).epsilon(1e-3).scale(left));
        }
    }
    // pressure.png: the rule's line beside the DEM's, over the bins each panel shows.
    const std::vector<ChartPanel> panels = pressurePanels(sc, w, s, std::nullopt, r->surface_m, &*r);
    REQUIRE(panels.size() == 3);
    for (size_t k = 0; k < 3; ++k) {
        const ChartLine& line = panels[k].lines.back();
        CHECK(line.label.rfind("CSR dry bulk", 0) == 0);
        const WallProfile prof = s.profile(int(k), w.time());
        std::vector<double> want;
        for (size_t b = 0; b < prof.centre_m.size(); ++b)
            if (k == 0 || prof.centre_m[b] < r->surface_m) want.push_back(r->plates[k].rule_pa[b] / 1e3);
        CHECK(line.y == want);
        CHECK(line.x == panels[k].lines[0].x);
    }
    const std::string heading = pressureHeading(sc, w, s, std::nullopt, &*r);
    CHECK(heading.find(fmt::format("psi = 30 deg, rho = {:.4g} kg/m3", rho)) != std::string::npos);
    sc.container.type = ContainerType::segments;
    CHECK_FALSE(compareWithRule(sc, w, s));
}
