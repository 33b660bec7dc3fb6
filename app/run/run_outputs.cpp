// The files a run leaves in its folder. Each is written to a temporary name and renamed.
#include <filesystem>
#include <sys/resource.h>
#include <fmt/format.h>

#include "atomic_file.h"
#include "build/build_info.h"
#include "csv_writer.h"
#include "packing.h"
#include "run/derived.h"
#include "run/energy_report.h"
#include "run/forecast.h"
#include "run/run_figures.h"
#include "run/rule_compare.h"
#include "run/wall_results.h"
#include "run/runner.h"
#include "run_page.h"
#include "snapshot.h"
#include "vtk_writer.h"

namespace oh {
namespace {

nlohmann::json fitJson(const SurfaceFit& f, const char* method)
{
    return {{"angle_deg", f.angle_deg}, {"angle_se_deg", f.angle_se_deg}, {"residual_m", f.residual_m},
            {"r_squared", f.r_squared}, {"columns", f.columns}, {"x_range_m", {f.x0_m, f.x1_m}}, {"method", method}};
}

/// The page's frame `index` and the index file that makes it the last one.
void writePageFrame(const std::string& dir, const World& w, int index)
{
    std::filesystem::create_directories(inDir(dir, "frames"));
    writeFileAtomically(inDir(dir, pageFramePath(index)), pageFrameJs(w, index));
    writeFileAtomically(inDir(dir, "frames/index.js"), pageFrameIndexJs(index + 1));
}

/// run.js: the title, summary.json (null while the run goes on) and the series so far (the rows
/// as numbers).
std::string runDataJs(const std::string& title, const nlohmann::json& summary, const CsvTable& series)
{
    nlohmann::json rows = nlohmann::json::array();
    const std::vector<std::vector<double>> v = series.columnValues();
    for (size_t r = 0; r < series.rowCount(); ++r) {
        nlohmann::json row = nlohmann::json::array();
        for (const std::vector<double>& c : v) row.push_back(c[r]);
        rows.push_back(std::move(row));
    }
    const nlohmann::json data = {{"title", title}, {"summary", summary},
                                 {"series", {{"columns", series.columns()}, {"rows", rows}}}};
    return "OREHOLD.run(" + data.dump() + ");\n";
}

/// The x extent of the container's active walls.
std::pair<double, double> containerExtent(const World& w)
{
    double x0 = INFINITY, x1 = -INFINITY;
    for (const WallState& s : w.wallStates())
        if (s.active) x0 = std::min({x0, s.a.x(), s.b.x()}), x1 = std::max({x1, s.a.x(), s.b.x()});
    return {x0, x1};
}

} // namespace

double Runner::surfaceBinM() const
{
    return sc_.output.surface_bin_m > 0 ? sc_.output.surface_bin_m : 4.0 * largestRadius(sc_.sizes);
}

CargoShape Runner::cargoNow(SurfaceProfile& profile) const
{
    const auto [x0, x1] = containerExtent(*world_);
    profile = surfaceProfile(world_->particles(), x0, x1, surfaceBinM());
    return cargoShape(world_->particles(), profile);
}

void Runner::writePage() const { writeFileAtomically(inDir(opt_.out_dir, "index.html"), runPageHtml()); }

void Runner::writeFrame()
{
    const World& w = *world_;
    writePageFrame(opt_.out_dir, w, clock_.frames);
    writeFileAtomically(inDir(opt_.out_dir, "run.js"), runDataJs(sc_.title, nullptr, series_)); // the series so far
    const std::string stem = fmt::format("frame_{:05d}", clock_.frames);
    if (sc_.output.vtk) {
        std::filesystem::create_directories(inDir(opt_.out_dir, "frames"));
        writeFileAtomically(inDir(opt_.out_dir, "frames/" + stem + "_particles.vtp"), particlesVtp(w));
        writeFileAtomically(inDir(opt_.out_dir, "frames/" + stem + "_contacts.vtp"), contactsVtp(w));
        if (!w.particles().shapes.empty())
            writeFileAtomically(inDir(opt_.out_dir, "frames/" + stem + "_polygons.vtp"), polygonsVtp(w));
        frame_files_.emplace_back(w.time(), "frames/" + stem + "_particles.vtp");
        writeFileAtomically(inDir(opt_.out_dir, "particles.pvd"), pvdCollection(frame_files_));
    }
    if (sc_.output.pictures) {
        std::filesystem::create_directories(inDir(opt_.out_dir, "pictures"));
        SnapshotDef d;
        d.color_by = sc_.output.color_by;
        renderSnapshot(w, d, inDir(opt_.out_dir, "pictures/" + stem + ".png"), "");
    }
    clock_.frames += 1;
    clock_.next_frame_s += sc_.output.frame_every_s;
}

std::vector<ExpectOutcome> Runner::writeResults() const
{
    const World& w = *world_;
    const std::string& dir = opt_.out_dir;
    writeFileAtomically(inDir(dir, "walls.csv"), wallProfileCsv(w, *sensors_, w.time()));
    writeFileAtomically(inDir(dir, "series.csv"), series_.str());
    writeFileAtomically(inDir(dir, "particles.csv"), particleStateCsv(w));
    if (sc_.output.vtk) {
        writeFileAtomically(inDir(dir, "final_particles.vtp"), particlesVtp(w));
        writeFileAtomically(inDir(dir, "final_contacts.vtp"), contactsVtp(w));
        writeFileAtomically(inDir(dir, "final_walls.vtp"), wallsVtp(w));
        if (!w.particles().shapes.empty()) writeFileAtomically(inDir(dir, "final_polygons.vtp"), polygonsVtp(w));
        auto frames = frame_files_;
        frames.emplace_back(w.time(), "final_particles.vtp");
        writeFileAtomically(inDir(dir, "particles.pvd"), pvdCollection(frames));
    }
    if (sc_.output.pictures) {
        SnapshotDef d;
        d.color_by = sc_.output.color_by;
        renderSnapshot(w, d, inDir(dir, "final.png"), inDir(dir, "final.svg"));
    }

    const std::optional<RuleComparison> rule = compareWithRule(sc_, w, *sensors_);
    std::vector<std::string> names;
    for (const WallDef& wd : w.walls()) names.push_back(wd.name);
    Vec2 wall_force = Vec2::Zero();
    const nlohmann::json walls = wallResultsJson(names, *sensors_, w.time(), rule ? &*rule : nullptr, &wall_force);
    const double weight = w.totalMass() * w.gravity().norm();
    const auto [x0, x1] = containerExtent(w);
    const double diameter = 2.0 * largestRadius(sc_.sizes);
    const double surface = surfaceHeight(w, x0, x1, diameter);
    const double bulk_density = w.totalMass() / ((x1 - x0) * surface * sc_.sensors.walls.thickness_m);
    const std::optional<JanssenBox> janssen = runJanssen(sc_, w, bulk_density, surface);
    if (sc_.output.pictures) {
        const RuleComparison* r = rule ? &*rule : nullptr;
        renderCharts(pressureHeading(sc_, w, *sensors_, janssen, r), pressurePanels(sc_, w, *sensors_, janssen, surface, r),
                     2, inDir(dir, "pressure.png"), inDir(dir, "pressure.svg"));
        renderCharts(sc_.title + ": time series", seriesPanels(series_), 3, inDir(dir, "series.png"), "");
    }
    nlohmann::json results = {
        {"particles", w.particles().size()},
        {"removed_particles", clock_.removed_particles},
        {"total_mass_kg_m", w.totalMass()},
        {"weight_n_m", weight},
        {"surface_height_m", surface},
        {"bulk_density_kg_m3", bulk_density},
        {"walls", walls},
        {"force_balance", weight > 0 ? wall_force.dot(w.gravity().normalized()) / weight : 0.0},
        {"kinetic_energy_j_m", w.kineticEnergy()},
        {"surface_fit", fitJson(fitSurface(w.particles(), diameter, 0.15),
                                "line through column tops (one largest diameter wide), 15 % of the "
                                "heap's extent left out at each end")},
        {"surface_sampled", fitJson(fitSurfaceSampled(w.particles(), diameter, 0.15),
                                    "line through the highest particle top within one largest diameter of "
                                    "abscissae one diameter apart (Lethe, Ai et al. 2011), same extent")},
        {"window_s", sc_.sensors.window_s},
    };
    if (rule) results["rule"] = ruleBasisJson(*rule);
    historyResults(results["walls"], results);
    SurfaceProfile final_profile;
    results["cargo"] = {{"after_fill", cargoJson(clock_.after_fill)}, {"final", cargoJson(cargoNow(final_profile))}};
    writeFileAtomically(inDir(dir, "surface.csv"), "state,x_m,top_m\n" + surfaceCsvRows("after_fill", fill_profile_) +
                                                       surfaceCsvRows("final", final_profile));
    results["trim"] = {{"particles", clock_.trimmed_particles}, {"mass_kg_m", clock_.trimmed_mass_kg_m}};
    if (sc_.fill.method == FillMethod::pour)
        results["pour"] = {{"mass_kg_m", clock_.pour.mass_kg_m}, {"particles", clock_.pour.particles},
                           {"end_s", clock_.pour.end_s}, {"stopped_by", clock_.pour.done == 2 ? "level" : "mass"}};
    if (sc_.shift.detect) results.update(shiftResults());
    if (w.keepsEnergyBalance()) results["energy"] = energyResultsJson(w);
    if (janssen)
        results["janssen"] = {{"k0", janssen->k0}, {"c1_per_m", janssen->c1_per_m},
                              {"unit_weight_n_m3", janssen->unit_weight_n_m3}, {"bottom_pa", janssen->bottomPa()}};
    // The settle phases' sums, in their order (the same additions as a running sum), and the
    // names of those settle_max ended: their length is what the forecast could not foresee.
    double settle_time_s = 0;
    int unsettled = 0;
    std::string unsettled_note;
    nlohmann::json settle = nlohmann::json::array();
    for (const SettleRecord& r : settle_records_) {
        settle_time_s += r.duration_s;
        unsettled += !r.settled;
        if (!r.settled) unsettled_note += (unsettled_note.empty() ? "" : ", ") + settlePhaseName(r.layer);
        settle.push_back(settleRecordJson(r, expectedSettleS(sc_.procedure)));
    }
    nlohmann::json timings = {
        {"wall_seconds", clock_.wall_seconds},
        {"steps", clock_.steps_run},
        {"simulated_s", w.time()},
        {"particle_steps_per_s", clock_.wall_seconds > 0 ? clock_.particle_steps / clock_.wall_seconds : 0.0},
        {"settle_phases", settle_records_.size()},
        {"settle_phases_not_settled", unsettled},
        {"settle_time_s", settle_time_s},
        {"settle", settle},
        {"settle_criterion", fmt::format("kinetic energy per particle < {:g} J/m (checked every {:g} s, "
                                         "after at least {:g} s, at most {:g} s per phase)",
                                         sc_.procedure.settle_energy_j_m, sc_.procedure.settle_check_s,
                                         sc_.procedure.settle_min_s, sc_.procedure.settle_max_s)},
        {"events_start_s", clock_.t0_s},
    };
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    // The forecast (run/forecast.h) against the time loop's wall clock: ratio = actual / forecast.
    const auto orNone = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json("none"); };
    const nlohmann::json run_time = {
        {"forecast_s", orNone(clock_.forecast.wall_s)},
        {"forecast_longest_s", orNone(clock_.forecast.longest_s)},
        {"actual_s", clock_.wall_seconds},
        {"cpu_s", clock_.cpu_seconds},
        {"ratio", orNone(clock_.wall_seconds / clock_.forecast.wall_s)},
        {"peak_rss_mb", double(usage.ru_maxrss) * 1024.0 / 1e6},  // Linux: KiB; this process (a resume: since it started)
    };
    const std::vector<ExpectOutcome> expectations = checkExpectations(sc_.expect, results);
    nlohmann::json summary = {{"build", buildJson()}, {"scenario", scenarioJson(sc_)}, {"derived", derivedJson(sc_, w)},
                              {"timings", timings}, {"run_time", run_time}, {"results", results},
                              {"expectations", expectationsJson(expectations)}};
    writeFileAtomically(inDir(dir, "summary.json"), summary.dump(2) + "\n");
    writePageFrame(dir, w, clock_.frames); // the final state, after the periodic frames
    writeFileAtomically(inDir(dir, "run.js"), runDataJs(sc_.title, summary, series_));
    writePage();
    // The forecast beside the wall time, so that a user sees how far it was (none where no
    // preflight made one: a Runner built directly, as in the tests).
    const std::string forecast = std::isfinite(clock_.forecast.wall_s)
                                     ? fmt::format(" (forecast {:.2g} s, longest {:.2g} s)", clock_.forecast.wall_s, clock_.forecast.longest_s)
                                     : "";
    if (!unsettled_note.empty()) unsettled_note = " (" + unsettled_note + " ended at settle_max, not settled)";
    if (!opt_.quiet)
        fmt::print("{}: {} particles, settled in {:.3f} s simulated{}, {:.1f} s wall{}, {:.3g} particle-steps/s; "
                   "force balance {:.5f}; results in {}\n", sc_.title, w.particles().size(), settle_time_s, unsettled_note,
                   clock_.wall_seconds, forecast, timings["particle_steps_per_s"].get<double>(), results["force_balance"].get<double>(), dir);
    return expectations;
}

} // namespace oh
