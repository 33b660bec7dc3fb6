#include "export/import_lammps.h"

#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <regex>
#include <sstream>

#include "atomic_file.h"
#include "csv_writer.h"
#include "errors.h"
#include "export/lammps_mapping.h"
#include "scenario/scenario.h"

namespace oh {
namespace {

std::string readText(const std::string& path)
{
    std::ifstream in(path);
    if (!in) throw InputError(fmt::format("{}: cannot open (is it a folder written by orehold export-lammps and run by LAMMPS?)", path));
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

struct DeckFacts {
    double dt_s;
    long long stride;     ///< steps between dump snapshots
    double thickness_m;   ///< 1 for 2D discs, the slab's for --3d-slab
};

/// What import needs from the deck, as export-lammps wrote it.
DeckFacts deckFacts(const std::string& path)
{
    const std::string deck = readText(path);
    std::smatch dt, stride, slab;
    if (!std::regex_search(deck, dt, std::regex(R"(\ntimestep (\S+)\n)")) ||
        !std::regex_search(deck, stride, std::regex(R"(variable dump_step equal stride\(\d+,\d+,(\d+)\))")) ||
        !std::regex_search(deck, slab, std::regex(R"(\nvariable slab_thickness equal (\S+)\n)")))
        throw InputError(fmt::format("{}: no `timestep`, `variable dump_step` or `variable slab_thickness` line (not a deck "
                                     "of orehold export-lammps)", path));
    return {std::stod(dt[1]), std::stoll(stride[1]), std::stod(slab[1])};
}

} // namespace

WallSensors importLammpsWalls(const std::string& dir, double* window_end_s)
{
    const std::filesystem::path d(dir);
    const ScenarioDef sc = loadScenario((d / "scenario.toml").string(), {});
    const std::vector<WallDef> walls = containerWalls(sc);
    const DeckFacts deck = deckFacts((d / "in.orehold").string());
    const double dt = deck.dt_s;
    const long long stride = deck.stride;
    WallSensors sensors(walls, sc.sensors.walls);

    const std::string path = (d / "dump.walls.orehold").string();
    std::istringstream in(readText(path));
    std::string line;
    long long first = -1, last = -1;
    int n = 0;
    auto fail = [&](const std::string& what) { throw InputError(fmt::format("{}:{}: {}", path, n, what)); };
    auto next = [&]() {
        if (!std::getline(in, line)) fail("the file ends inside a snapshot");
        ++n;
    };
    while (std::getline(in, line)) {
        ++n;
        if (line != "ITEM: TIMESTEP") fail(fmt::format("expected 'ITEM: TIMESTEP', read '{}'", line));
        next();
        const long long step = std::stoll(line);
        next(), next();
        const long atoms = std::stol(line);
        for (int k = 0; k < 4; ++k) next();  // box bounds
        next();
        if (line.rfind("ITEM: ATOMS ", 0) != 0) fail("expected 'ITEM: ATOMS ...'");
        std::vector<std::string> cols;
        std::istringstream hs(line.substr(12));
        for (std::string c; hs >> c;) cols.push_back(c);
        auto col = [&](const std::string& name) {
            for (size_t k = 0; k < cols.size(); ++k)
                if (cols[k] == name) return int(k);
            fail(fmt::format("no column '{}' in the dump", name));
            return -1;
        };
        struct WallCols { int flag, fx, fy, cx, cy; };
        std::vector<WallCols> wc;
        for (const WallDef& w : walls) {
            const std::string f = "f_w_" + lammpsWallId(w.name);
            wc.push_back({col(f + "[1]"), col(f + "[2]"), col(f + "[3]"), col(f + "[5]"), col(f + "[6]")});
        }
        const int cx = col("x"), cy = col("y");
        if (first < 0) sensors.reset((step - stride) * dt);  // each snapshot stands for the `stride` steps before it
        first = first < 0 ? step : first;
        last = step;
        sensors.countStep();
        for (long a = 0; a < atoms; ++a) {
            next();
            std::vector<double> v;
            std::istringstream rs(line);
            for (double x; rs >> x;) v.push_back(x);
            if (v.size() != cols.size()) fail(fmt::format("{} values for {} columns", v.size(), cols.size()));
            for (size_t k = 0; k < walls.size(); ++k)
                if (v[wc[k].flag] > 0)  // the fix gives the force on the particle; the wall gets minus it, per metre
                    sensors.add(int(k), walls[k].p0, walls[k].p1, Vec2(v[cx], v[cy]), Vec2(v[wc[k].cx], v[wc[k].cy]),
                                -Vec2(v[wc[k].fx], v[wc[k].fy]) / deck.thickness_m);
        }
    }
    if (first < 0) throw InputError(fmt::format("{}: no snapshot (did LAMMPS run the deck to its end?)", path));
    *window_end_s = last * dt;
    return sensors;
}

int importLammpsCommand(const std::string& dir, const std::string& out_dir)
{
    double t_end = 0;
    const WallSensors sensors = importLammpsWalls(dir, &t_end);
    const ScenarioDef sc = loadScenario((std::filesystem::path(dir) / "scenario.toml").string(), {});
    std::vector<std::string> names;
    for (const WallDef& w : containerWalls(sc)) names.push_back(w.name);
    std::error_code ec;
    std::filesystem::create_directories(out_dir, ec);
    if (ec) throw InputError(fmt::format("--out {}: cannot create the run folder ({})", out_dir, ec.message()));
    writeFileAtomically((std::filesystem::path(out_dir) / "walls.csv").string(), wallProfileCsv(names, sensors, t_end));
    fmt::print("{}: LAMMPS wall contacts binned into {}/walls.csv ({} walls, window ending at {:.6g} s)\n", dir, out_dir,
               names.size(), t_end);
    return 0;
}

} // namespace oh
