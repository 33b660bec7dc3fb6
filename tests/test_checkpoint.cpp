// A checkpoint that is missing, truncated, corrupt, of another format or of another scenario is
// refused with an InputError saying which, and the file is left as it was.
#include <doctest/doctest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

#include "errors.h"
#include "run/checkpoint_file.h"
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

/// A run of the small box stopped at 0.02 s: its folder holds a good checkpoint.
const std::string& goodCheckpoint()
{
    static const std::string bytes = [] {
        const fs::path dir = scratch("orehold_ckpt_good");
        fs::remove_all(dir);
        RunOptions opt = optionsFor(dir);
        opt.stop_at_s = 0.02;
        REQUIRE(Runner(loadScenario(kSmallBox, {}), opt).run() == 130);
        return slurp(dir / "checkpoint.bin");
    }();
    return bytes;
}

/// Resumes the small box (with `sets`) from `bytes`; returns the InputError's message, or "loaded".
std::string resumeFrom(const std::string& bytes, const std::vector<std::string>& sets = {})
{
    const fs::path dir = scratch("orehold_ckpt_bad");
    fs::remove_all(dir);
    fs::create_directories(dir);
    spit(dir / "checkpoint.bin", bytes);
    std::string msg = "loaded";
    try {
        Runner::resume(loadScenario(kSmallBox, sets), optionsFor(dir));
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

TEST_CASE("checkpoint: the fuzzer's findings are refused (tests/fuzz_regressions/checkpoint, as fuzz/fuzz_checkpoint.cpp)")
{
    const ScenarioDef sc = loadScenario(kSmallBox, {});
    int files = 0;
    for (const auto& e : fs::directory_iterator(std::string(OREHOLD_SOURCE_DIR) + "/tests/fuzz_regressions/checkpoint")) {
        const std::string input = slurp(e.path());
        REQUIRE(!input.empty());
        // First byte odd: the rest is a payload, sealed as valid for the scenario (the fuzz target's rule).
        const std::string bytes = input[0] & 1 ? sealCheckpoint(input.substr(1), checkpointStamp(sc)) : input.substr(1);
        CHECK_MESSAGE(resumeFrom(bytes) != "loaded", e.path().string());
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
