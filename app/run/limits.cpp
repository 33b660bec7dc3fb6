#include "run/limits.h"

#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "errors.h"
#include "run/energy_report.h"
#include "wall_sensors.h"

namespace oh {

Footprint footprint(const ScenarioDef& s)
{
    Footprint f;
    f.particles = scenarioParticleCount(s);
    const double sim_s = simulatedAtMostS(s, f.particles);
    const OutputDef& o = s.output;
    f.frames = (o.frame_every_s > 0 ? int(std::min(1e9, std::floor(sim_s / o.frame_every_s))) + 1 : 0) + 1;
    // series.csv's columns (runner.cpp's seriesColumns): time, energy, contacts, count, phase, two per wall;
    // with a motion also bins.csv's (pressure_history.h): two times, per wall its force and its bins.
    double columns = 5.0 + 2.0 * double(containerWalls(s).size()) + (s.motion.active ? 8 : 0) +
                     (s.shift.detect ? 2 : 0) + (o.energy ? double(energySeriesColumns().size()) : 0);
    if (s.motion.active) {
        columns += 2;
        for (const WallDef& w : containerWalls(s)) columns += 1 + wallBinCount((w.p1 - w.p0).norm(), s.sensors.walls);
    }
    const double series_values = (sim_s / o.series_every_s + 1) * columns;
    f.memory_bytes = kBaseMemoryBytes + f.particles * kMemoryBytesPerParticle + series_values * kSeriesBytesPerValue;
    const double frame_bytes = f.particles * (kPageFrameBytesPerParticle + (o.vtk ? kVtkFrameBytesPerParticle : 0)) +
                               (o.pictures ? kPictureBytes : 0);
    f.disk_bytes = f.frames * frame_bytes + series_values * 24;  // {:.17g} and a comma
    return f;
}

double memAvailableBytes(const std::string& meminfo_path)
{
    std::ifstream in(meminfo_path);
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream words(line);
        std::string key;
        double kib = NAN;
        if (words >> key >> kib && key == "MemAvailable:") return kib * 1024.0;
    }
    return NAN;
}

void refuseOverMemoryOrDisk(const ScenarioDef& s, const Footprint& f, double available_bytes)
{
    if (f.memory_bytes > available_bytes)
        throw InputError(fmt::format("{}: {} particles need about {:.3g} MB of memory ({:.0f} bytes per particle and "
                                     "the series), more than the {:.3g} MB available (MemAvailable); use fewer particles",
                                     s.file, f.particles, f.memory_bytes / 1e6, kMemoryBytesPerParticle,
                                     available_bytes / 1e6));
    if (f.disk_bytes > s.output.max_disk_bytes)
        throw InputError(fmt::format("{}: output.max_disk_mb = {:g}: the {} frames of {} particles would write about "
                                     "{:.4g} MB, more than that (allowed: 0.001 to 1e9 MB; or fewer frames: a longer "
                                     "output.frame_every, output.vtk or output.pictures false)",
                                     s.file, s.output.max_disk_bytes / 1e6, f.frames, f.particles, f.disk_bytes / 1e6));
}

void refuseOverTime(const ScenarioDef& s, double forecast_s, double max_time_s)
{
    if (forecast_s > max_time_s)
        throw InputError(fmt::format("{}: --max-time {:g} s: the forecast run time is {:.3g} s", s.file, max_time_s,
                                     forecast_s));
}

Preflight preflight(const ScenarioDef& s, double max_time_s)
{
    Preflight p;
    p.footprint = footprint(s);
    p.memory_available_bytes = memAvailableBytes("/proc/meminfo");
    refuseOverMemoryOrDisk(s, p.footprint, p.memory_available_bytes);
    p.calibration = calibrate(s);
    p.forecast = forecastRun(s, p.footprint.particles, p.calibration.time_step_s, p.calibration.particleStepsPerS(),
                             p.calibration.startupSPerParticle());
    refuseOverTime(s, p.forecast.wall_s, max_time_s);
    return p;
}

nlohmann::json preflightJson(const Preflight& p)
{
    nlohmann::json out = forecastJson(p.forecast, p.calibration);
    out["memory_estimate_mb"] = p.footprint.memory_bytes / 1e6;
    out["memory_available_mb"] = std::isfinite(p.memory_available_bytes) ? nlohmann::json(p.memory_available_bytes / 1e6)
                                                                          : nlohmann::json("unknown");
    out["frames_at_most"] = p.footprint.frames;
    out["disk_estimate_mb"] = p.footprint.disk_bytes / 1e6;
    return out;
}

} // namespace oh
