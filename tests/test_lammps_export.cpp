// export-lammps: the unit conversions and the deck's structure. Running the deck in LAMMPS and
// comparing with orehold is tests/lammps_crosscheck.sh.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "errors.h"
#include "export/import_lammps.h"
#include "export/lammps_deck.h"
#include "export/lammps_mapping.h"
#include "scenario/scenario.h"

using namespace oh;

namespace {

const std::string kSmallBox = std::string(OREHOLD_SOURCE_DIR) + "/scenarios/tutorial/small_box.toml";

struct Exported {
    ScenarioDef sc;
    World world;
    LammpsDeck deck;
};

Exported exportSmallBox(std::vector<std::string> sets, const std::string& rolling_as = "", double slab_m = 0)
{
    ScenarioDef sc = loadScenario(kSmallBox, sets);
    World w(sc.world, scenarioParticles(sc), containerWalls(sc));
    LammpsExportOptions opt;
    opt.rolling_as = rolling_as;
    opt.first_run_s = 0.1;
    opt.slab_m = slab_m;
    LammpsDeck deck = lammpsDeck(sc, w, opt);
    return {std::move(sc), std::move(w), std::move(deck)};
}

int countMatches(const std::string& s, const std::regex& re)
{
    return int(std::distance(std::sregex_iterator(s.begin(), s.end(), re), std::sregex_iterator()));
}

} // namespace

TEST_CASE("LAMMPS's Tsuji damping argument reproduces orehold's dashpot 2 zeta sqrt(m K)")
{
    for (double zeta : {0.01, 0.07, 0.3, 0.6, 1.0, 3.0}) {
        const double e = tsujiArgumentForDampingRatio(zeta);
        CHECK(tsujiPrefactor(e) == doctest::Approx(2.0 * zeta).epsilon(1e-12));
    }
    // Critical damping needs an argument below 0 (a(0) = 1.2728 < 2): a(-0.12115) = 2.0000.
    CHECK(tsujiArgumentForDampingRatio(1.0) == doctest::Approx(-0.12115).epsilon(1e-3));
    CHECK(tsujiArgumentForDampingRatio(0.63) > 0.0);
    CHECK(std::isnan(tsujiArgumentForDampingRatio(6.0)));
    CHECK(std::isnan(tsujiArgumentForDampingRatio(1e-5)));
}

TEST_CASE("LAMMPS 2021's sphere mass (4/3) pi r^3 rho gives orehold's disc mass per metre")
{
    const double r = 0.004, rho = 3000.0, m = M_PI * r * r * rho;
    const double rho_l = lammpsDiscDensity(m, r);
    CHECK(4.0 / 3.0 * M_PI * r * r * r * rho_l == doctest::Approx(m).epsilon(1e-14));
    CHECK(rho_l == doctest::Approx(0.75 * rho / r).epsilon(1e-14));
}

TEST_CASE("The small box exports: stiffness, damping, walls, one init, every particle")
{
    const Exported x = exportSmallBox({"contact.rolling=\"none\"", "contact.slip_reset=\"spring_dashpot\""});
    const ContactLaw& law = x.world.law();
    const std::string& in = x.deck.input;
    // Particle-particle and wall stiffness as hooke K_n; the wall's is twice the pair's (rigid wall).
    std::smatch m;
    REQUIRE(std::regex_search(in, m, std::regex(R"(pair_coeff \* \* hooke (\S+) (\S+) damping tsuji tangential linear_history (\S+) (\S+) (\S+) limit_damping)")));
    CHECK(std::stod(m[1]) == doctest::Approx(law.k_n_pp).epsilon(1e-9));
    CHECK(tsujiPrefactor(std::stod(m[2])) == doctest::Approx(2.0 * law.zeta_n).epsilon(1e-8));
    CHECK(std::stod(m[3]) == doctest::Approx(law.kappa * law.k_n_pp).epsilon(1e-9));
    // LAMMPS's tangential dashpot xgammat * a sqrt(m K_n) = orehold's 2 zeta_t sqrt(m kappa K_n).
    CHECK(std::stod(m[4]) * 2.0 * law.zeta_n == doctest::Approx(2.0 * law.zeta_t * std::sqrt(law.kappa)).epsilon(1e-9));
    CHECK(std::stod(m[5]) == doctest::Approx(std::tan(34.0 * M_PI / 180.0)).epsilon(1e-9));
    std::smatch wb;
    REQUIRE(std::regex_search(in, wb, std::regex(R"(fix w_bottom all wall/gran granular hooke (\S+) .* tangential linear_history \S+ \S+ (\S+) limit_damping yplane 0 NULL contacts)")));
    CHECK(std::stod(wb[1]) == doctest::Approx(2.0 * law.k_n_pp).epsilon(1e-9));
    CHECK(std::stod(wb[2]) == doctest::Approx(std::tan(30.0 * M_PI / 180.0)).epsilon(1e-9));
    CHECK(in.find("fix w_left all wall/gran") != std::string::npos);
    CHECK(in.find("xplane 0 NULL contacts") != std::string::npos);
    CHECK(in.find("xplane NULL 0.10000000000000001 contacts") != std::string::npos);
    CHECK(in.find(fmt::format("timestep {:.17g}", x.world.timeStep())) != std::string::npos);
    CHECK(in.find("fix integrate all nve/sphere disc") != std::string::npos);
    CHECK(in.find("fix gravity all gravity 9.8100000000000005 vector 0 -1 0") != std::string::npos);
    // One init: the first run is the only plain one, later ones skip setup, the restart skips init.
    CHECK(countMatches(in, std::regex(R"(\nrun \d+\n)")) == 1);
    CHECK(countMatches(in, std::regex(R"(\nrun \d+ pre no post no\n)")) == 1);
    CHECK(in.find("write_restart restart.orehold noinit") != std::string::npos);
    CHECK(x.deck.first_run_steps == std::llround(0.1 / x.world.timeStep()));
    // The data file: every particle, with a density that gives back its mass.
    const Particles& p = x.world.particles();
    CHECK(x.deck.data.find(fmt::format("\n{} atoms\n", p.size())) != std::string::npos);
    std::istringstream data(x.deck.data.substr(x.deck.data.find("Atoms # sphere")));
    std::string line;
    std::getline(data, line), std::getline(data, line);
    for (size_t i = 0; i < p.size(); ++i) {
        int id, type;
        double diameter, density, px, py, pz;
        data >> id >> type >> diameter >> density >> px >> py >> pz;
        REQUIRE(id == int(i) + 1);
        CHECK(M_PI / 6.0 * diameter * diameter * diameter * density == doctest::Approx(p.mass[i]).epsilon(1e-14));
        CHECK(px == p.pos[i].x());
        CHECK(py == p.pos[i].y());
    }
}

TEST_CASE("What LAMMPS cannot express is refused or named")
{
    // The paper's rotation cap (the default) is refused unless mapped on request.
    CHECK_THROWS_AS(exportSmallBox({}), InputError);
    const Exported none = exportSmallBox({}, "none");
    CHECK(none.deck.input.find("rolling sds") == std::string::npos);
    const Exported sds = exportSmallBox({}, "sds");
    std::smatch m;
    REQUIRE(std::regex_search(sds.deck.input, m, std::regex(R"(pair_coeff .* rolling sds (\S+) (\S+) (\S+) limit_damping)")));
    CHECK(std::stod(m[3]) == doctest::Approx(2.5));
    CHECK(std::stod(m[1]) == doctest::Approx(2.25 * sds.world.law().k_n_pp * 2.5 * 2.5).epsilon(1e-9));
    // Every note is in the deck's header too.
    for (const std::string& n : sds.deck.notes) CHECK(sds.deck.input.find("#   - " + n) != std::string::npos);
    // The default slip reset (spring + dashpot) is LAMMPS's; the spring alone is only approximated.
    const auto slipNoted = [](const Exported& x) {
        bool noted = false;
        for (const std::string& n : x.deck.notes) noted |= n.find("slip_reset = spring ") != std::string::npos;
        return noted;
    };
    CHECK_FALSE(slipNoted(sds));
    CHECK(slipNoted(exportSmallBox({"contact.slip_reset=\"spring\""}, "sds")));
    CHECK_THROWS_AS(exportSmallBox({"particles.shape=\"polygon\""}, "none"), InputError);
    CHECK_THROWS_AS(exportSmallBox({"contact.damping_ratio=8.0"}, "none"), InputError);
    // Spheres and Hertz are not mapped yet.
    CHECK_THROWS_AS(exportSmallBox({"particles.body=\"sphere\"", "contact.normal=\"hertz\"", "contact.tangential=\"mindlin\""}, "none"),
                    InputError);
}

TEST_CASE("import-lammps bins a dump's wall contacts as orehold's sensors do")
{
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "orehold_import_lammps_test";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    auto write = [&](const char* name, const std::string& text) { std::ofstream(dir / name) << text; };
    write("scenario.toml", "[particles]\nradius_min = \"5 mm\"\nradius_max = \"5 mm\"\nclasses = 1\ncount = 1\n"
                           "[container]\nwidth = \"100 mm\"\nheight = \"200 mm\"\n[sensors]\nbins = 10\n");
    write("in.orehold", "units si\nvariable slab_thickness equal 1\ntimestep 1e-05\nvariable dump_step equal stride(20,40,10)\n");
    // One disc on the floor at x = 15 mm (bin 1 of 10 mm), pushed down by 3 N/m then 1 N/m; the fix
    // reports the force on the particle, +y from the floor, and 0.5 N/m along +x.
    std::string dump;
    for (const auto& [step, fy] : {std::pair{20, 3.0}, std::pair{30, 1.0}})
        dump += fmt::format("ITEM: TIMESTEP\n{}\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS ff ff pp\n0 1\n0 1\n0 1\n"
                            "ITEM: ATOMS id x y radius f_w_bottom[1] f_w_bottom[2] f_w_bottom[3] f_w_bottom[5] f_w_bottom[6] "
                            "f_w_left[1] f_w_left[2] f_w_left[3] f_w_left[5] f_w_left[6] "
                            "f_w_right[1] f_w_right[2] f_w_right[3] f_w_right[5] f_w_right[6]\n"
                            "1 0.015 0.005 0.005 1 0.5 {} 0.015 0 0 0 0 0 0 0 0 0 0 0\n", step, fy);
    write("dump.walls.orehold", dump);
    double t_end = 0;
    const WallSensors s = importLammpsWalls(dir.string(), &t_end);
    CHECK(t_end == doctest::Approx(30e-5));
    const WallProfile floor = s.profile(0, t_end);
    REQUIRE(floor.normal_pa.size() == 10);
    CHECK(floor.normal_pa[1] == doctest::Approx(2.0 / 0.01));  // mean 2 N/m over 10 mm x 1 m
    CHECK(floor.shear_pa[1] == doctest::Approx(-0.5 / 0.01));  // the wall is pulled towards -x
    CHECK(floor.contacts[1] == doctest::Approx(1.0));
    CHECK(floor.window_s == doctest::Approx(20e-5));           // two snapshots of 10 steps
    CHECK(floor.normal_pa[0] == 0.0);
    CHECK(floor.normal_pa[2] == 0.0);
    CHECK(s.profile(1, t_end).normal_force_n == 0.0);
    write("dump.walls.orehold", dump.substr(0, dump.size() - 40));
    CHECK_THROWS_AS(importLammpsWalls(dir.string(), &t_end), InputError);
    std::string garbled = dump;
    garbled.replace(garbled.find("1 0.015 0.005"), 13, "1 0.015 abcde");
    write("dump.walls.orehold", garbled);
    CHECK_THROWS_WITH_AS(importLammpsWalls(dir.string(), &t_end), doctest::Contains("dump.walls.orehold:10: not a number"),
                         InputError);
    write("dump.walls.orehold", dump);

    SUBCASE("the run folder: series.csv, particles.csv and summary.json from the deck's last files")
    {
        // The disc weighs 2 N/m (m = 2 / 9.81 kg/m): the floor's mean 2 N/m carries it all.
        const double m = 2.0 / 9.81;
        write("final.particles.orehold", fmt::format("ITEM: TIMESTEP\n40\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS ff ff pp\n"
                                                     "0 1\n0 1\n0 1\nITEM: ATOMS id x y vx vy omegaz radius mass\n"
                                                     "1 0.015 0.005 0.5 0 100 0.005 {:.17g}\n", m));
        write("series.orehold.txt", "# Time-averaged data for fix series\n# TimeStep v_ke v_bottom_fx v_bottom_fy "
                                    "v_left_fx v_left_fy v_right_fx v_right_fy\n20 0.25 1 2 3 4 5 6\n40 0.5 1 2 3 4 5 6\n");
        const std::filesystem::path out = dir / "run";
        REQUIRE(importLammpsCommand(dir.string(), out.string()) == 0);
        std::ifstream js(out / "summary.json");
        const nlohmann::json summary = nlohmann::json::parse(js);
        const nlohmann::json& r = summary["results"];
        CHECK(summary["engine"]["name"] == "LAMMPS");
        CHECK(r["particles"] == 1);
        CHECK(r["total_mass_kg_m"].get<double>() == doctest::Approx(m));
        CHECK(r["walls"][0]["name"] == "bottom");
        CHECK(r["walls"][0]["normal_force_n_m"].get<double>() == doctest::Approx(2.0));
        CHECK(r["force_balance"].get<double>() == doctest::Approx(1.0));
        // Translational 0.5 m v^2 plus the disc's spin m r^2 omega^2 / 4 (relative: the values are small).
        CHECK(r["kinetic_energy_j_m"].get<double>() / (0.5 * m * 0.25 + m * 25e-6 * 1e4 / 4) == doctest::Approx(1.0).epsilon(1e-12));
        std::ifstream cs(out / "series.csv");
        std::string header, row1, row2;
        std::getline(cs, header), std::getline(cs, row1), std::getline(cs, row2);
        CHECK(header == "t_s,kinetic_energy_j_m,bottom_fx_n_m,bottom_fy_n_m,left_fx_n_m,left_fy_n_m,right_fx_n_m,right_fy_n_m");
        CHECK(row2 == "0.00040000000000000002,0.5,1,2,3,4,5,6");
        std::ifstream ps(out / "particles.csv");
        std::string line;
        int lines = 0;
        while (std::getline(ps, line)) ++lines;
        CHECK(lines == 2);
        write("series.orehold.txt", "# TimeStep v_ke v_bottom_fx\n20 0.25 1\n");
        CHECK_THROWS_WITH_AS(importLammpsCommand(dir.string(), out.string()),
                             doctest::Contains("series.orehold.txt:1: no column 'v_bottom_fy'"), InputError);
    }
    std::filesystem::remove_all(dir);
}

TEST_CASE("--3d-slab: layers of spheres along z, per-metre outputs, Hertz contacts")
{
    // 5 mm largest radius: layers 10.5 mm apart, two in 21 mm; the second mirrored about x = 50 mm.
    const Exported x = exportSmallBox({}, "none", 0.021);
    const Particles& p = x.world.particles();
    CHECK(x.deck.data.find(fmt::format("\n{} atoms\n", 2 * p.size())) != std::string::npos);
    CHECK(x.deck.data.find("0 0.021000000000000001 zlo zhi") != std::string::npos);
    std::istringstream data(x.deck.data.substr(x.deck.data.find("Atoms # sphere")));
    std::string line;
    std::getline(data, line), std::getline(data, line);
    for (size_t k = 0; k < 2 * p.size(); ++k) {
        int id, type;
        double diameter, density, px, py, pz;
        data >> id >> type >> diameter >> density >> px >> py >> pz;
        const size_t i = k % p.size();
        CHECK(density == 3000.0);  // true spheres
        CHECK(diameter == doctest::Approx(2.0 * p.radius[i]));
        CHECK(px == doctest::Approx(k < p.size() ? p.pos[i].x() : 0.1 - p.pos[i].x()).epsilon(1e-12));
        CHECK(pz == doctest::Approx(k < p.size() ? 0.00525 : 0.01575).epsilon(1e-12));
    }
    const std::string& in = x.deck.input;
    CHECK(in.find("dimension 3\n") != std::string::npos);
    CHECK(in.find("variable slab_thickness equal 0.021000000000000001\n") != std::string::npos);
    CHECK(in.find("enforce2d") == std::string::npos);
    CHECK(in.find("fix integrate all nve/sphere\n") != std::string::npos);
    CHECK(in.find("variable bottom_fy equal -c_w_bottom_sum[2]/v_slab_thickness") != std::string::npos);
    // Tsuji's damping at orehold's restitution: critical damping, e = exp(-2).
    CHECK(in.find(fmt::format("pair_coeff * * hertz/material 10000000 {:.10g} 0.3 damping tsuji", std::exp(-2.0))) != std::string::npos);
    CHECK_THROWS_AS(exportSmallBox({}, "sds", 0.021), InputError);
}

TEST_CASE("A convex hold section exports as region half-planes, and a ridge in the floor is refused")
{
    const std::string hold = std::string(OREHOLD_SOURCE_DIR) + "/scenarios/tutorial/hold_section.toml";
    ScenarioDef sc = loadScenario(hold, {"particles.count=100"});
    World w(sc.world, scenarioParticles(sc), containerWalls(sc));
    LammpsExportOptions opt;
    opt.rolling_as = "none";
    const LammpsDeck deck = lammpsDeck(sc, w, opt);
    // hopper_left runs from (0, 60 mm) down to (80 mm, 0): its inner normal is (0.6, 0.8).
    std::smatch m;
    REQUIRE(std::regex_search(deck.input, m, std::regex(R"(region r_hopper_left plane 0 0.059999999999999998 0 (\S+) (\S+) 0\n)")));
    CHECK(std::stod(m[1]) == doctest::Approx(0.6));
    CHECK(std::stod(m[2]) == doctest::Approx(0.8));
    CHECK(deck.input.find("fix w_hopper_left all wall/gran/region granular hooke") != std::string::npos);
    CHECK(deck.input.find("limit_damping region r_hopper_left contacts\n") != std::string::npos);
    CHECK(countMatches(deck.input, std::regex(R"(\nregion r_\w+ plane )")) == int(w.walls().size()));

    const std::filesystem::path ridge = std::filesystem::temp_directory_path() / "orehold_ridge_test.toml";
    std::ofstream(ridge) << "[particles]\ncount = 20\nfill_top = \"150 mm\"\n[contact]\nrolling = \"none\"\n"
                            "[container]\ntype = \"segments\"\n"
                            "[[container.walls]]\nname = \"a\"\nfrom = [\"0 mm\", \"0 mm\"]\nto = [\"50 mm\", \"10 mm\"]\n"
                            "[[container.walls]]\nname = \"b\"\nfrom = [\"50 mm\", \"10 mm\"]\nto = [\"100 mm\", \"0 mm\"]\n"
                            "[[container.walls]]\nname = \"l\"\nfrom = [\"0 mm\", \"0 mm\"]\nto = [\"0 mm\", \"200 mm\"]\n"
                            "[[container.walls]]\nname = \"r\"\nfrom = [\"100 mm\", \"0 mm\"]\nto = [\"100 mm\", \"200 mm\"]\n";
    const ScenarioDef bad = loadScenario(ridge.string(), {});
    const World wb(bad.world, scenarioParticles(bad), containerWalls(bad));
    CHECK_THROWS_AS(lammpsDeck(bad, wb, opt), InputError);
    std::filesystem::remove(ridge);
}
