// The output layer on a small scene: VTK, CSV and snapshot files, and the atomic writer.
// (VTK's own reader checks the .vtp files in tests/vtk_readback.py.)
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

#include "atomic_file.h"
#include "csv_writer.h"
#include "errors.h"
#include "output_scene.h"
#include "snapshot.h"
#include "vtk_writer.h"
#include "wall_sensors.h"

using namespace oh;
namespace fs = std::filesystem;

namespace {

/// A fresh folder for one test case, removed at its end.
struct TempDir {
    fs::path path = fs::temp_directory_path() / fmt::format("orehold_test_outputs_{}", ::getpid());
    TempDir()
    {
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDir() { fs::remove_all(path); }
    std::string operator/(const std::string& name) const { return (path / name).string(); }
};

std::string readFile(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

size_t lineCount(const std::string& text)
{
    size_t n = 0;
    for (char c : text) n += c == '\n';
    return n;
}

/// Files in dir whose name holds ".tmp." (what the atomic writer must never leave behind).
int leftoverTemporaries(const fs::path& dir)
{
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir))
        n += e.path().filename().string().find(".tmp.") != std::string::npos;
    return n;
}

/// The scene is built once: the test cases only read it.
const World& scene()
{
    static const World w = test::outputScene();
    return w;
}

} // namespace

TEST_CASE("outputs: particles.vtp holds one vertex per particle with every array")
{
    const World& w = scene();
    const std::string vtp = particlesVtp(w);
    const size_t n = w.particles().size();
    CHECK(vtp.find(fmt::format("NumberOfPoints=\"{}\" NumberOfVerts=\"{}\"", n, n)) != std::string::npos);
    for (const char* name : {"radius", "velocity", "omega", "contact_count", "force", "locked", "angle",
                             "is_polygon"})
        CHECK_MESSAGE(vtp.find(fmt::format("Name=\"{}\"", name)) != std::string::npos, name);
}

TEST_CASE("outputs: polygons.vtp holds one polygon cell per polygonal particle")
{
    static const World w = test::outputPolygonScene();
    const Particles& p = w.particles();
    const size_t polygons = test::polygonCount(w);
    REQUIRE(polygons == 12);
    REQUIRE(polygons < p.size());
    size_t corners = 0;
    for (size_t i = 0; i < p.size(); ++i)
        if (!p.isDisc(i)) corners += p.shapes[p.shape[i]].count;

    const std::string vtp = polygonsVtp(w);
    CHECK(vtp.find(fmt::format("NumberOfPoints=\"{}\" NumberOfVerts=\"0\" NumberOfLines=\"0\""
                               " NumberOfStrips=\"0\" NumberOfPolys=\"{}\"",
                               corners, polygons)) != std::string::npos);
    CHECK(vtp.find("<Polys>") != std::string::npos);
    for (const char* name : {"particle_id", "speed", "contact_count", "connectivity", "offsets"})
        CHECK_MESSAGE(vtp.find(fmt::format("Name=\"{}\"", name)) != std::string::npos, name);
    // The last offset closes the last polygon at the total vertex count.
    const size_t offsets = vtp.find("Name=\"offsets\"");
    const size_t end = vtp.find("</DataArray>", offsets);
    const size_t last = vtp.rfind('\n', vtp.rfind('\n', end) - 1);
    CHECK(std::strtoull(vtp.c_str() + last + 1, nullptr, 10) == corners);

    // particles.vtp still has a vertex per particle, and says which are polygons.
    const std::string all = particlesVtp(w);
    CHECK(all.find(fmt::format("NumberOfPoints=\"{}\" NumberOfVerts=\"{}\"", p.size(), p.size())) !=
          std::string::npos);
    CHECK(all.find("Name=\"is_polygon\"") != std::string::npos);

    // Without polygons: an empty, well-formed PolyData.
    const std::string none = polygonsVtp(scene());
    CHECK(none.find("NumberOfPoints=\"0\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\""
                    " NumberOfPolys=\"0\"") != std::string::npos);
    CHECK(none.find("</VTKFile>") != std::string::npos);

    // A snapshot of the mixed scene renders.
    TempDir dir;
    renderSnapshot(w, SnapshotDef{}, dir / "polygons.png", dir / "polygons.svg");
    CHECK(readFile(dir / "polygons.png").rfind("\x89PNG\r\n\x1a\n", 0) == 0);
    CHECK(readFile(dir / "polygons.svg").find("<svg") != std::string::npos);
    CHECK(leftoverTemporaries(dir.path) == 0);
}

TEST_CASE("outputs: contacts.vtp holds one line per touching contact, and walls.vtp the walls")
{
    const World& w = scene();
    const size_t touching = w.contacts().touchingCount();
    REQUIRE(touching > 0);
    const std::string vtp = contactsVtp(w);
    CHECK(vtp.find(fmt::format("NumberOfPoints=\"{}\" NumberOfVerts=\"0\" NumberOfLines=\"{}\"",
                               2 * touching, touching)) != std::string::npos);
    for (const char* name : {"normal_force", "tangential_force", "sliding"})
        CHECK_MESSAGE(vtp.find(fmt::format("Name=\"{}\"", name)) != std::string::npos, name);
    CHECK(wallsVtp(w).find("NumberOfLines=\"3\"") != std::string::npos);
}

TEST_CASE("outputs: pvd collection lists the frames with escaped names")
{
    const std::string pvd = pvdCollection({{0.0, "frames/p_0.vtp"}, {0.25, "a&b.vtp"}});
    CHECK(pvd.find("timestep=\"0\" group=\"\" part=\"0\" file=\"frames/p_0.vtp\"") != std::string::npos);
    CHECK(pvd.find("timestep=\"0.25\" group=\"\" part=\"0\" file=\"a&amp;b.vtp\"") != std::string::npos);
}

TEST_CASE("outputs: CSV tables have a row per particle and per wall bin, and values round-trip")
{
    const World& w = scene();
    const std::string state = particleStateCsv(w);
    CHECK(lineCount(state) == w.particles().size() + 1);
    const std::string row1 = state.substr(state.find('\n') + 1);
    CHECK(std::strtod(row1.c_str() + row1.find(',') + 1, nullptr) == w.particles().pos[0].x());

    WallSensors sensors(w, WallSensorDef{}); // 20 bins per wall
    sensors.reset(w.time());
    sensors.observe(w);
    const std::string profile = wallProfileCsv(w, sensors, w.time());
    CHECK(profile.rfind("wall,bin,centre_m,normal_pa,shear_pa,contacts,window_s\n", 0) == 0);
    CHECK(lineCount(profile) == 20 * w.walls().size() + 1);
    CHECK(profile.find("\nbottom,19,") != std::string::npos);

    CsvTable table({"t_s", "kinetic_j_m"});
    table.addRow({0.5, 1e-3});
    table.addRow({1.0, 0.1});
    CHECK(table.rowCount() == 2);
    CHECK(table.str() == "t_s,kinetic_j_m\n0.5,0.001\n1,0.10000000000000001\n");
    CHECK_THROWS_AS(table.addRow({1.0}), std::invalid_argument);
}

TEST_CASE("outputs: a table's saved rows come back only whole (columnValues reads them without looking)")
{
    CsvTable saved({"t_s", "kinetic_j_m"});
    saved.addRow({0.5, 1e-3});
    saved.addRow({1.0, NAN});
    CsvTable back({"t_s", "kinetic_j_m"});
    back.restoreRows(saved.rows(), 2, "ckpt: series");
    CHECK(back.str() == saved.str());
    CHECK(back.columnValues()[0] == std::vector<double>{0.5, 1.0});
    const auto refusal = [](const std::string& rows, size_t count) {
        CsvTable t({"t_s", "kinetic_j_m"});
        try {
            t.restoreRows(rows, count, "ckpt: series");
        } catch (const InputError& e) {
            CHECK(t.rowCount() == 0);  // left as it was
            return std::string(e.what());
        }
        return std::string("restored");
    };
    CHECK(refusal("0.5,0.001\n", 1) == "restored");
    CHECK(refusal("0.5,0.001\n", 2) == "ckpt: series: saved row 2 is not 2 numbers separated by commas");  // past the end
    CHECK(refusal("0.5,0.001\n", 6) == "ckpt: series: 6 rows saved in 10 bytes");
    CHECK(refusal("0.5,0.001\n1,2\n", 1) == "ckpt: series: bytes after the 1 rows saved");
    CHECK(refusal("0.5;0.001\n", 1) == "ckpt: series: saved row 1 is not 2 numbers separated by commas");
    CHECK(refusal("0.5,x\n", 1) == "ckpt: series: saved row 1 is not 2 numbers separated by commas");
    CHECK(refusal("0.5,0.001,3\n", 1) == "ckpt: series: saved row 1 is not 2 numbers separated by commas");
    CHECK(refusal("0.5,0.001", 1) == "ckpt: series: saved row 1 is not 2 numbers separated by commas");
}

TEST_CASE("outputs: the atomic writer leaves the whole file and no temporary")
{
    TempDir dir;
    writeFileAtomically(dir / "a.txt", "first");
    writeFileAtomically(dir / "a.txt", "second, longer");
    CHECK(readFile(dir / "a.txt") == "second, longer");
    CHECK(leftoverTemporaries(dir.path) == 0);

    // A writer that fails half way leaves the old file as it was.
    CHECK_THROWS_AS(writeFileAtomically(dir / "a.txt",
                                        [](std::ostream& out) {
                                            out << "partial";
                                            throw std::runtime_error("stop");
                                        }),
                    std::runtime_error);
    CHECK(readFile(dir / "a.txt") == "second, longer");
    CHECK(leftoverTemporaries(dir.path) == 0);

    const std::string missing = dir / "no/such/folder/x.vtp";
    try {
        writeFileAtomically(missing, "x");
        FAIL("no exception for a missing folder");
    } catch (const OutputError& e) {
        const std::string msg = e.what();
        INFO(msg);
        CHECK(msg.find(missing) != std::string::npos);
        CHECK(msg.find("No such file or directory") != std::string::npos);
    }
}

TEST_CASE("outputs: removeTemporaries deletes what killed writes left, nothing else")
{
    TempDir dir;
    fs::create_directories(dir.path / "frames");
    for (const char* f : {"series.csv.tmp.123", "frames/f_particles.vtp.tmp.9", "keep.tmp.txt", "keep.tmp.", "keep.tmp.12a",
                          "series.csv"})
        writeFileAtomically(dir / f, "x");
    CHECK(removeTemporaries(dir.path.string()) == 2);
    CHECK_FALSE(fs::exists(dir / "series.csv.tmp.123"));
    CHECK_FALSE(fs::exists(dir / "frames/f_particles.vtp.tmp.9"));
    for (const char* f : {"keep.tmp.txt", "keep.tmp.", "keep.tmp.12a", "series.csv"}) CHECK_MESSAGE(fs::exists(dir / f), f);
    CHECK(removeTemporaries((dir.path / "absent").string()) == 0);
}

TEST_CASE("outputs: snapshot writes a PNG and an SVG for every colour field")
{
    TempDir dir;
    SnapshotDef def;
    for (const char* field : {"speed", "contact_count", "locked", "radius", "force"}) {
        def.color_by = field;
        renderSnapshot(scene(), def, dir / (def.color_by + ".png"), dir / (def.color_by + ".svg"));
        CHECK(readFile(dir / (def.color_by + ".png")).rfind("\x89PNG\r\n\x1a\n", 0) == 0);
        CHECK(readFile(dir / (def.color_by + ".svg")).find("<svg") != std::string::npos);
    }
    CHECK(leftoverTemporaries(dir.path) == 0);

    def.color_by = "x";
    CHECK_THROWS_WITH_AS(renderSnapshot(scene(), def, dir / "x.png", ""),
                         "snapshot.color_by: unknown field 'x' (allowed: speed, contact_count, "
                         "locked, radius, force)",
                         InputError);
    CHECK_FALSE(fs::exists(dir / "x.png"));
}

TEST_CASE("outputs: snapshot pressure bars, one per loaded bin, and a turned view")
{
    TempDir dir;
    const World w = test::outputScene();
    SnapshotDef def;
    def.force_chains = false;
    WallSensorDef bins;
    bins.bins = 4;
    WallSensors sensors(w, bins);
    sensors.observe(w);
    size_t loaded = 0;
    for (size_t k = 0; k < w.walls().size(); ++k) {
        def.wall_pressure.push_back(sensors.profile(int(k), w.time()));
        for (double p : def.wall_pressure.back().normal_pa) loaded += p > 0;
    }
    REQUIRE(loaded >= 3);
    REQUIRE(loaded < 12);  // some bins empty: those get no bar
    renderSnapshot(w, def, "", dir / "bars.svg");
    const std::string svg = readFile(dir / "bars.svg");
    size_t bars = 0;
    for (size_t at = svg.find("fill-opacity:0.75"); at != std::string::npos; at = svg.find("fill-opacity:0.75", at + 1)) ++bars;
    CHECK(bars == loaded);

    // The 0.1 m x 0.2 m box turned a quarter: wider than tall (upright it is twice as tall as wide).
    auto pngSize = [](const std::string& png) {  // IHDR: width and height, big-endian, at bytes 16 and 20
        auto be = [&](size_t at) { return (uint32_t(uint8_t(png[at])) << 24) | (uint32_t(uint8_t(png[at + 1])) << 16) |
                                          (uint32_t(uint8_t(png[at + 2])) << 8) | uint32_t(uint8_t(png[at + 3])); };
        return std::pair<uint32_t, uint32_t>(be(16), be(20));
    };
    SnapshotDef plain;
    renderSnapshot(w, plain, dir / "upright.png", "");
    plain.view_angle_rad = M_PI / 2;
    renderSnapshot(w, plain, dir / "turned.png", "");
    const auto upright = pngSize(readFile(dir / "upright.png")), turned = pngSize(readFile(dir / "turned.png"));
    CHECK(upright.second > upright.first);
    CHECK(turned.second < turned.first);
}
