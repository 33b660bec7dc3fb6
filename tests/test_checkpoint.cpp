// A checkpoint that is missing, truncated, corrupt, of another format or of another scenario is
// refused with an InputError saying which, and the file is left as it was.
#include <doctest/doctest.h>
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

#include "errors.h"
#include "fuzz/checkpoint_cases.h"
#include "run/checkpoint_file.h"
#include "run/pour.h"
#include "run/runner.h"
#include "scenario/scenario.h"
#include "small_box.h"
#include "world_state.h"

using namespace oh;
namespace fs = std::filesystem;

namespace {

/// A folder of this process's own: ctest -j runs the cases of this file side by side.
fs::path scratch(const char* name) { return fs::temp_directory_path() / fmt::format("{}_{}", name, getpid()); }

void spit(const fs::path& p, const std::string& bytes) { std::ofstream(p, std::ios::binary) << bytes; }

RunOptions optionsFor(const fs::path& dir)
{
    RunOptions opt;
    opt.out_dir = dir.string();
    opt.quiet = true;
    return opt;
}

/// The checkpoint of a run of `scenario` (with `sets`) stopped at stop_s.
std::string checkpointOf(const std::string& scenario, const std::vector<std::string>& sets, double stop_s)
{
    const fs::path dir = scratch("orehold_ckpt_good");
    fs::remove_all(dir);
    RunOptions opt = optionsFor(dir);
    opt.stop_at_s = stop_s;
    REQUIRE(Runner(loadScenario(scenario, sets), opt).run() == 130);
    return slurp(dir / "checkpoint.bin");
}

/// A run of the small box stopped at 0.02 s: its folder holds a good checkpoint.
const std::string& goodCheckpoint()
{
    static const std::string bytes = checkpointOf(kSmallBox, {}, 0.02);
    return bytes;
}

/// Resumes `scenario` (with `sets`) from `bytes`; returns the InputError's message, or "loaded".
std::string resumeFrom(const std::string& bytes, const std::vector<std::string>& sets = {},
                       const std::string& scenario = kSmallBox)
{
    const fs::path dir = scratch("orehold_ckpt_bad");
    fs::remove_all(dir);
    fs::create_directories(dir);
    spit(dir / "checkpoint.bin", bytes);
    std::string msg = "loaded";
    try {
        Runner::resume(loadScenario(scenario, sets), optionsFor(dir));
    } catch (const InputError& e) {
        msg = e.what();
    }
    CHECK_MESSAGE(slurp(dir / "checkpoint.bin") == bytes, "a refused checkpoint was changed");
    return msg;
}

constexpr size_t kHeader = kCheckpointHeaderBytes;

} // namespace

TEST_CASE("checkpoint: the good one loads, and FNV-1a is the published function")
{
    CHECK(fnv1a64("") == 14695981039346656037ull);
    CHECK(fnv1a64("a") == 0xaf63dc4c8601ec8cull); // FNV-1a 64 test vector
    REQUIRE(goodCheckpoint().size() > kHeader);
    CHECK(resumeFrom(goodCheckpoint()) == "loaded");
}

TEST_CASE("checkpoint: missing, truncated or corrupt is refused")
{
    const std::string& good = goodCheckpoint();
    const fs::path dir = scratch("orehold_ckpt_missing");
    fs::remove_all(dir);
    fs::create_directories(dir);
    CHECK_THROWS_WITH_AS(Runner::resume(loadScenario(kSmallBox, {}), optionsFor(dir)),
                         doctest::Contains("no checkpoint to resume from"), InputError);

    CHECK(resumeFrom("").find("truncated checkpoint (0 bytes") != std::string::npos);
    CHECK(resumeFrom(std::string(100, 'x')).find("not an orehold checkpoint") != std::string::npos);
    CHECK(resumeFrom(good.substr(0, 20)).find("truncated checkpoint (20 bytes") != std::string::npos);
    for (size_t keep : {kHeader, kHeader + 100, good.size() / 2, good.size() - 1})
        CHECK_MESSAGE(resumeFrom(good.substr(0, keep)).find("truncated checkpoint") != std::string::npos, keep);
    CHECK(resumeFrom(good + "x").find("overlong checkpoint") != std::string::npos);
    for (size_t at : {kHeader, kHeader + 200, good.size() / 2, good.size() - 1}) {
        std::string bad = good;
        bad[at] ^= 0x10;
        CHECK_MESSAGE(resumeFrom(bad).find("corrupt checkpoint (checksum mismatch)") != std::string::npos, at);
    }
}

TEST_CASE("checkpoint: another format, another build's layout or another scenario is refused")
{
    const std::string& good = goodCheckpoint();
    std::string other_format = good;
    other_format[16] = char(kCheckpointFormat + 1);
    CHECK(resumeFrom(other_format).find(fmt::format("checkpoint format {}, this build reads format {}", kCheckpointFormat + 1,
                                                    kCheckpointFormat)) != std::string::npos);
    CHECK(resumeFrom(std::string("orehold-ckpt-2\0\0", 16) + good.substr(16)).find("older format") != std::string::npos);
    std::string other_layout = good;
    other_layout[24] ^= 1;
    CHECK(resumeFrom(other_layout).find("another data layout") != std::string::npos);
    CHECK(resumeFrom(good, {"seed=8"}).find("checkpoint of another scenario") != std::string::npos);
    CHECK(resumeFrom(good, {"contact.friction_wall=\"29 deg\""}).find("checkpoint of another scenario") != std::string::npos);
}

TEST_CASE("checkpoint: a sealed payload with impossible particles is refused (the reader behind the checksum)")
{
    const std::string payload = goodCheckpoint().substr(kHeader);
    const ScenarioDef sc = loadScenario(kSmallBox, {});
    // Payload: RunClock, the settle records (a count, none yet at 0.02 s), then the state: magic
    // 16, time, step, n, then each array as count + data.
    uint64_t records = 1;
    std::memcpy(&records, payload.data() + sizeof(RunClock), sizeof records);
    REQUIRE(records == 0);
    const size_t n_at = sizeof(RunClock) + 8 + 16 + 8 + 8;
    uint64_t n = 0;
    std::memcpy(&n, payload.data() + n_at, sizeof n);
    REQUIRE(n > 0);
    const size_t pos_x = n_at + 8 + 8;                               // pos[0].x
    const size_t radius_0 = pos_x + 3 * (16 * n + 8) + 3 * (8 * n + 8); // after pos, vel, force, angle, omega, torque
    const auto patched = [&](size_t at, double v) {
        std::string p = payload;
        std::memcpy(p.data() + at, &v, sizeof v);
        return sealCheckpoint(p, checkpointStamp(sc));
    };
    CHECK(resumeFrom(patched(pos_x, std::nan(""))).find("particle 0: position") != std::string::npos);
    CHECK(resumeFrom(patched(radius_0, 0.0)).find("particle 0: radius, mass or inertia out of range") != std::string::npos);
    double r0 = 0;
    std::memcpy(&r0, payload.data() + radius_0, sizeof r0);
    CHECK(r0 == doctest::Approx(4e-3).epsilon(0.26)); // the offset is right: a radius of the 3 to 5 mm discs
    CHECK(resumeFrom(sealCheckpoint(payload.substr(0, payload.size() / 2), checkpointStamp(sc))).find("truncated in") !=
          std::string::npos);
    CHECK(resumeFrom(sealCheckpoint(payload.substr(0, payload.size() - 4), checkpointStamp(sc))).find("ends early") !=
          std::string::npos);
    CHECK(resumeFrom(sealCheckpoint(payload + "x", checkpointStamp(sc))).find("bytes left over") != std::string::npos);
}

TEST_CASE("checkpoint: a sealed run clock with a counter or an awaited time out of range is refused, naming it")
{
    // Sealed as valid, as a faulty build or the fuzzer would (its runs): the clock is the payload's first bytes.
    struct Run {
        std::string scenario;
        std::vector<std::string> sets;
        std::string payload;
    };
    std::vector<Run> runs;
    for (const FuzzCheckpointCase& c : fuzzCheckpointCases()) {
        Run r{std::string(OREHOLD_SOURCE_DIR) + "/scenarios/" + c.scenario, c.sets, {}};
        r.payload = checkpointOf(r.scenario, r.sets, c.stop_s).substr(kHeader);
        REQUIRE(resumeFrom(sealCheckpoint(r.payload, checkpointStamp(loadScenario(r.scenario, r.sets))), r.sets, r.scenario) == "loaded");
        runs.push_back(r);
    }
    const Run &box = runs[0], &layers = runs[1], &pour = runs[2];  // the small box, in two layers, a pour with a trim
    const auto with = [](const Run& r, size_t at, auto v) {
        std::string p = r.payload;
        std::memcpy(p.data() + at, &v, sizeof v);
        return resumeFrom(sealCheckpoint(p, checkpointStamp(loadScenario(r.scenario, r.sets))), r.sets, r.scenario);
    };
    const auto refused = [&](const Run& r, size_t at, auto v, const std::string& says) {
        const std::string msg = with(r, at, v);
        CHECK_MESSAGE(msg.find("checkpoint.bin: run clock: " + says) != std::string::npos, std::string(msg + " (wanted: " + says + ")"));
    };
    // Counters: each list's own length at most.
    CHECK(with(layers, offsetof(RunClock, layers_added), int32_t(2)) == "loaded");
    refused(layers, offsetof(RunClock, layers_added), int32_t(3), "layers_added = 3 out of range (allowed: 1 to 2)");
    refused(box, offsetof(RunClock, layers_added), int32_t(0), "layers_added = 0 out of range (allowed: 1 to 1)");
    CHECK(with(pour, offsetof(RunClock, trims_done), int32_t(1)) == "loaded");
    refused(pour, offsetof(RunClock, trims_done), int32_t(2), "trims_done = 2 out of range (allowed: 0 to 1)");
    refused(box, offsetof(RunClock, trims_done), int32_t(-1), "trims_done = -1 out of range (allowed: 0 to 0)");
    refused(box, offsetof(RunClock, frames), int32_t(-1), "frames = -1 out of range");
    refused(box, offsetof(RunClock, pour) + offsetof(PourState, done), int32_t(3), "pour.done = 3 out of range (allowed: 0 to 2)");
    refused(pour, offsetof(RunClock, pour) + offsetof(PourState, idle_batches), int32_t(kBlockedBatches),
            fmt::format("pour.idle_batches = {} out of range (allowed: 0 to {})", kBlockedBatches, kBlockedBatches - 1));
    refused(pour, offsetof(RunClock, pour) + offsetof(PourState, mass_kg_m), double(NAN), "pour.mass_kg_m = nan out of range");
    // Times: started by now; awaited within an interval of now (NaN or far off: waited for forever).
    refused(box, offsetof(RunClock, phase_start_s), double(NAN), "phase_start_s = nan out of range (allowed: 0 to 0.02");
    refused(box, offsetof(RunClock, phase_start_s), 1.0, "phase_start_s = 1 out of range");
    refused(box, offsetof(RunClock, t0_s), 0.5, "t0_s = 0.5 out of range");
    refused(box, offsetof(RunClock, phase), Phase::main, "t0_s = nan out of range");  // events timed from no end of fill
    CHECK(with(box, offsetof(RunClock, next_check_s), 0.02) == "loaded");
    for (double far : {1e300, -1e300, double(INFINITY), double(NAN)}) {
        refused(box, offsetof(RunClock, next_check_s), far, "next_check_s = ");
        refused(box, offsetof(RunClock, next_series_s), far, "next_series_s = ");
        refused(box, offsetof(RunClock, next_frame_s), far, "next_frame_s = ");
        refused(pour, offsetof(RunClock, pour) + offsetof(PourState, next_batch_s), far, "pour.next_batch_s = ");
    }
    // checkpoint_every = 0 (the small box's): the time is never awaited, any number will do.
    CHECK(with(box, offsetof(RunClock, next_checkpoint_s), 1e300) == "loaded");
    refused(box, offsetof(RunClock, next_checkpoint_s), double(NAN), "next_checkpoint_s = nan out of range");
    // The state's own clock: a time at which a step still moves it, a step count from 0.
    const size_t state_at = sizeof(RunClock) + 8 + 16;  // after the settle records (none yet) and the state's magic
    std::string msg = with(box, state_at, double(NAN));
    CHECK_MESSAGE(msg.find("state time nan s out of range (allowed: 0 to 1e+09 s)") != std::string::npos, msg);
    msg = with(box, state_at + 8, int64_t(-1));
    CHECK_MESSAGE(msg.find("step count -1 out of range") != std::string::npos, msg);
}

TEST_CASE("checkpoint: the fuzzer's findings are refused (tests/fuzz_regressions/checkpoint, as fuzz/fuzz_checkpoint.cpp)")
{
    int files = 0;
    for (const auto& e : fs::directory_iterator(std::string(OREHOLD_SOURCE_DIR) + "/tests/fuzz_regressions/checkpoint")) {
        const std::string input = slurp(e.path());
        REQUIRE(!input.empty());
        // The first byte picks the run and whether the rest is sealed as valid for it (the fuzz target's rule).
        const FuzzCheckpointCase& c = fuzzCheckpointCase(uint8_t(input[0]));
        const std::string scenario = std::string(OREHOLD_SOURCE_DIR) + "/scenarios/" + c.scenario;
        const std::string bytes = fuzzInputFile(input, checkpointStamp(loadScenario(scenario, c.sets)));
        CHECK_MESSAGE(resumeFrom(bytes, c.sets, scenario) != "loaded", e.path().string());
        ++files;
    }
    CHECK(files >= 1);
}

TEST_CASE("checkpoint: a state without particles, or with more than its bytes can hold, is refused (the fuzzer's findings)")
{
    const ScenarioDef sc = loadScenario(kSmallBox, {});
    const Particles p = scenarioParticles(sc);
    World w(sc.world, p, containerWalls(sc));
    w.removeParticles(std::vector<uint8_t>(w.particles().size(), 1));  // a run stops before its sink takes the last one
    REQUIRE(w.particles().size() == 0);
    std::stringstream state;
    writeWorldState(state, w);
    World again(sc.world, p, containerWalls(sc));
    // Before: the time step's check read the lightest of no particles.
    CHECK_THROWS_WITH_AS(readWorldState(state, again, "state"), doctest::Contains("state: particle count 0 out of range (allowed: 1 to the"),
                         InputError);
    CHECK(again.particles().size() == p.size());  // left as it was
    // A count of UINT64_MAX in a whole state (after the magic, the time and the step count) is
    // named as a count, before any array is read against it.
    std::stringstream whole;
    writeWorldState(whole, again);
    std::string bytes = whole.str();
    const uint64_t huge = UINT64_MAX;
    std::memcpy(bytes.data() + 32, &huge, sizeof huge);
    std::stringstream patched(bytes);
    CHECK_THROWS_WITH_AS(readWorldState(patched, again, "state"), doctest::Contains("state: particle count 18446744073709551615 out of range"),
                         InputError);
}

namespace {

/// Where the parts of a saved state begin, from its own counts (writeWorldState's order).
struct StateLayout {
    size_t vel = 0, shape = 0, shapes = 0, particle_contacts = 0, wall_contacts = 0, energy = 0;
};

StateLayout layoutOf(const std::string& s)
{
    size_t at = 16 + 8 + 8 + 8;  // magic, time, step, n
    const auto array = [&](size_t bytes_each) {
        const size_t begin = at;
        uint64_t count = 0;
        std::memcpy(&count, s.data() + at, sizeof count);
        at += 8 + count * bytes_each;
        return begin;
    };
    StateLayout l;
    array(sizeof(Vec2));  // pos
    l.vel = array(sizeof(Vec2));
    array(sizeof(Vec2));  // force
    for (int k = 0; k < 6; ++k) array(sizeof(double));  // angle, omega, torque, radius, mass, inertia
    array(sizeof(uint8_t)), array(sizeof(uint16_t));     // locked, contact_count
    l.shape = array(sizeof(int32_t));
    l.shapes = array(sizeof(PolygonShape));
    array(sizeof(uint8_t));  // material
    l.particle_contacts = array(sizeof(Contact));
    l.wall_contacts = array(sizeof(WallContact));
    l.energy = at;
    REQUIRE(at + sizeof(EnergyBalance) == s.size());
    return l;
}

/// readWorldState's refusal of `bytes` into a world of `sc`, or "loaded".
std::string stateRefusal(const ScenarioDef& sc, const std::string& bytes)
{
    World w(sc.world, scenarioParticles(sc), containerWalls(sc));
    std::stringstream in(bytes);
    try {
        readWorldState(in, w, "state");
    } catch (const InputError& e) {
        return e.what();
    }
    return "loaded";
}

template <class T>
std::string patchedAt(std::string bytes, size_t at, const T& v)
{
    std::memcpy(bytes.data() + at, &v, sizeof v);
    return bytes;
}

} // namespace

TEST_CASE("state: each of the reader's checks refuses its own corruption, by name")
{
    const ScenarioDef sc = loadScenario(kSmallBox, {});
    World w(sc.world, scenarioParticles(sc), containerWalls(sc));
    while (w.time() < 0.3) w.step();  // fallen: particle pairs and wall contacts in the lists
    std::stringstream out;
    writeWorldState(out, w);
    const std::string good = out.str();
    const StateLayout at = layoutOf(good);
    const uint64_t n = w.particles().size();
    REQUIRE(!w.contacts().particle.empty());
    REQUIRE(!w.contacts().wall.empty());
    REQUIRE(stateRefusal(sc, good) == "loaded");
    const auto refused = [&](const std::string& bytes, const std::string& says) {
        const std::string msg = stateRefusal(sc, bytes);
        CHECK_MESSAGE((msg.rfind("state: ", 0) == 0 && msg.find(says) != std::string::npos), std::string(msg + " (wanted: " + says + ")"));
    };
    refused(patchedAt(good, 0, 'x'), "not an orehold state file");
    refused(good.substr(0, 20), "truncated state file");
    refused(patchedAt(good, at.vel, n + 1), fmt::format("vel has {} entries, expected {}", n + 1, n));
    refused(patchedAt(good, at.shape + 8, int32_t(0)), "particle 0: shape index out of range");  // no polygon 0 among discs
    const size_t pc = at.particle_contacts + 8, wc = at.wall_contacts + 8;  // each list's first contact
    const Contact& c0 = w.contacts().particle[0];
    const std::string pair = fmt::format("contact ({}, {}): corrupt flags or spring", c0.i, c0.j);
    refused(patchedAt(good, pc + offsetof(Contact, touching), uint8_t(2)), pair);
    refused(patchedAt(good, pc + offsetof(Contact, sliding), uint8_t(2)), pair);
    refused(patchedAt(good, pc + offsetof(Contact, points), uint8_t(3)), pair);
    refused(patchedAt(good, pc + offsetof(Contact, xi), double(NAN)), pair);
    refused(patchedAt(good, pc + offsetof(Contact, xi) + 8, double(INFINITY)), pair);
    refused(patchedAt(good, wc + offsetof(Contact, touching), uint8_t(2)), "corrupt flags or spring");
    refused(patchedAt(good, pc + offsetof(Contact, i), int32_t(-1)), "contact with a particle out of range");
    refused(patchedAt(good, pc + offsetof(Contact, j), int32_t(n)), "contact with a particle out of range");
    refused(patchedAt(good, wc + offsetof(Contact, i), int32_t(n)), "wall contact out of range");
    refused(patchedAt(good, wc + offsetof(Contact, j), int32_t(w.walls().size())), "wall contact out of range");
    refused(patchedAt(good, at.energy, double(NAN)), "energy balance not finite");
    refused(patchedAt(good, at.energy + sizeof(EnergyBalance) - 8, double(-INFINITY)), "energy balance not finite");

    // Polygons: an outline of 2 vertices, or of one not finite.
    const ScenarioDef poly = loadScenario(std::string(OREHOLD_SOURCE_DIR) + "/scenarios/shapes/static_polygons.toml", {"particles.count=50"});
    std::stringstream saved;
    writeWorldState(saved, World(poly.world, scenarioParticles(poly), containerWalls(poly)));
    const std::string outlines = saved.str();
    const size_t first = layoutOf(outlines).shapes + 8;
    REQUIRE(stateRefusal(poly, outlines) == "loaded");
    CHECK(stateRefusal(poly, patchedAt(outlines, first + offsetof(PolygonShape, count), int32_t(2))).find("polygon with 2 vertices") !=
          std::string::npos);
    CHECK(stateRefusal(poly, patchedAt(outlines, first + offsetof(PolygonShape, v), double(NAN))).find("or a non-finite one") !=
          std::string::npos);
}
