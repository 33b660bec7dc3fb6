#include "scenario/scenario.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "contact_law/contact_law.h"
#include "errors.h"
#include "scenario/read_materials.h"
#include "scenario/read_motion.h"
#include "scenario/toml_reader.h"
#include "time_step.h"

namespace oh {
namespace {

constexpr double kInf = INFINITY;
constexpr double kDeg = M_PI / 180.0;

/// Puts "a.b.c = value" (value in TOML syntax) into the root table, creating tables on the way.
void applyOverride(toml::table& root, const std::string& file, const std::string& kv, Origins& origins)
{
    const size_t eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
        throw InputError(fmt::format("{} (--set): '{}': expected key=value, e.g. contact.friction_particle='\"20 deg\"'", file, kv));
    const std::string key = kv.substr(0, eq);
    const std::string value = kv.substr(eq + 1);
    toml::table parsed;
    try {
        parsed = toml::parse("v = " + value);
    } catch (const toml::parse_error& e) {
        throw InputError(fmt::format("{} (--set): {}: value '{}' is not TOML ({}); strings need quotes, "
                                     "e.g. --set {}='\"20 deg\"'", file, key, value, e.description(), key));
    }
    toml::table* t = &root;
    size_t start = 0;
    for (size_t dot; (dot = key.find('.', start)) != std::string::npos; start = dot + 1) {
        const std::string part = key.substr(start, dot - start);
        if (!t->contains(part)) t->insert(part, toml::table{});
        t = (*t)[part].as_table();
        if (!t) throw InputError(fmt::format("{} (--set): {}: '{}' is not a table", file, key, part));
    }
    t->insert_or_assign(key.substr(start), *parsed.get("v"));
    origins.recordOverride(key, *parsed.get("v"));
}

/// Lays `over` onto `base`: tables merge key by key, anything else replaces.
void mergeInto(toml::table& base, const toml::table& over)
{
    for (const auto& [k, v] : over) {
        toml::table* b = base[k].as_table();
        if (b && v.is_table()) mergeInto(*b, *v.as_table());
        else base.insert_or_assign(k, v);
    }
}

toml::table parseFile(const std::string& path)
{
    try {
        return toml::parse_file(path);
    } catch (const toml::parse_error& e) {
        if (e.source().begin.line == 0)
            throw InputError(fmt::format("{}: cannot read the scenario ({})", path, e.description()));
        throw InputError(fmt::format("{}:{}: TOML syntax error: {}", path, e.source().begin.line, e.description()));
    }
}

/// A scenario may start from another: `base = "static_box.toml"` (relative to its own folder)
/// takes every key of that file, then its own keys on top.
toml::table parseWithBase(const std::string& path, int depth, Origins& origins)
{
    toml::table t = parseFile(path);
    const toml::node* b = t.get("base");
    if (!b) {
        origins.record(t, "", path);
        return t;
    }
    const auto rel = b->value<std::string>();
    if (!rel) throw InputError(fmt::format("{}:{}: base: expected a file name", path, b->source().begin.line));
    if (depth > 8) throw InputError(fmt::format("{}: base: more than 8 levels of base files (a cycle?)", path));
    const std::string base_path = (std::filesystem::path(path).parent_path() / *rel).string();
    if (!std::filesystem::exists(base_path))
        throw InputError(fmt::format("{}:{}: base: no such file '{}'", path, b->source().begin.line, base_path));
    toml::table merged = parseWithBase(base_path, depth + 1, origins);
    t.erase("base");
    origins.record(t, "", path);
    mergeInto(merged, t);
    return merged;
}

void readMaterial(Section s, MaterialDef& m, WallMaterialDef& w)
{
    m.density_kg_m3 = s.quantity("density", Dim::density, m.density_kg_m3, 1e-6, 1e6, "> 0 kg/m3");
    m.youngs_modulus_pa = s.quantity("youngs_modulus", Dim::pressure, m.youngs_modulus_pa, 1.0, 1e13, "1 Pa to 10000 GPa");
    m.poisson_ratio = s.number("poisson_ratio", m.poisson_ratio, -0.999, 0.499, "(-1, 0.5)");
    if (s.has("wall_youngs_modulus"))
        w.youngs_modulus_pa = s.quantity("wall_youngs_modulus", Dim::pressure, kInf, 1.0, 1e13, "1 Pa to 10000 GPa (omit for rigid walls)");
    w.poisson_ratio = s.number("wall_poisson_ratio", w.poisson_ratio, -0.999, 0.499, "(-1, 0.5)");
    s.finish();
}

/// The unit a contact parameter declares, as the reader's dimension and its factor to the member.
Dim contactDim(const ContactParameter& p, double& per_unit)
{
    per_unit = std::string(p.unit) == "deg" ? kDeg : 1.0;
    if (std::string(p.unit) == "m/s") return Dim::velocity;
    return std::string(p.unit) == "deg" ? Dim::angle : Dim::pressure;
}

} // namespace

bool usedHere(Section& s, const ContactParameter& p, const ContactLawDef& c)
{
    const std::string used_by = p.used_by;  // "slot = name, name"
    const size_t eq = used_by.find(" = ");
    if (eq == std::string::npos) return true;
    const std::string slot = used_by.substr(0, eq);
    for (const ContactChoice& ch : contactChoices()) {
        if (slot != ch.key) continue;
        std::vector<std::string> names;
        for (size_t a = eq + 3, b; a <= used_by.size(); a = b + 2) {
            b = used_by.find(", ", a);
            if (b == std::string::npos) b = used_by.size();
            names.push_back(used_by.substr(a, b - a));
        }
        if (std::find(names.begin(), names.end(), c.*ch.value) != names.end()) return true;
        s.onlyWhen(p.key, fmt::format("{} = \"{}\"", slot, fmt::join(names, "\" or \"")), ch.key);
        return false;
    }
    return true;
}

namespace {

void readContact(Section s, ContactLawDef& c)
{
    for (const ContactChoice& ch : contactChoices()) c.*ch.value = s.choice(ch.key, c.*ch.value, ch.names());
    for (const ContactParameter& p : contactParameters()) {
        if (!usedHere(s, p, c) || (p.optional && !s.has(p.key))) continue;
        double& v = p.value ? c.*p.value : (c.*p.optional).emplace(0.0);
        if (*p.unit) {
            double k = 1;
            const Dim d = contactDim(p, k);
            v = s.quantity(p.key, d, v * k, p.lo * k, p.hi * k, p.allowed) / k;
        } else {
            v = s.number(p.key, v, p.lo, p.hi, p.allowed);
        }
    }
    if (c.normal == "hertz" && c.damping == "restitution" && s.has("tangential_damping_ratio"))
        s.fail("tangential_damping_ratio", "not with normal = \"hertz\" and damping = \"restitution\" (the tangential "
                                           "dashpot then follows the restitution, as in LIGGGHTS; allowed with damping = \"ratio\")");
    s.finish();
}

} // namespace

void readSizes(Section& s, SizeDistributionDef& d)
{
    if (s.has("radii")) {
        d.radii_m = s.quantities("radii", Dim::length, 1e-9, 10, "> 0 mm");
        d.fractions = s.numbers("fractions", 0, 1, "[0, 1]");
        if (d.fractions.size() != d.radii_m.size())
            s.fail("fractions", fmt::format("{} fractions for {} radii (need one each, summing to 1)",
                                            d.fractions.size(), d.radii_m.size()));
        double sum = 0;
        for (double f : d.fractions) sum += f;
        if (std::abs(sum - 1) > 1e-6) s.fail("fractions", fmt::format("sum to {} (allowed: 1)", sum));
        for (const char* k : {"radius_min", "radius_max", "classes"}) s.onlyWhen(k, "no radii list (radii and fractions replace it)");
    } else {
        d.r_min_m = s.quantity("radius_min", Dim::length, d.r_min_m, 1e-9, 10, "> 0 mm");
        d.r_max_m = s.quantity("radius_max", Dim::length, d.r_max_m, 1e-9, 10, "> 0 mm");
        if (d.r_max_m < d.r_min_m) s.fail("radius_max", "is smaller than radius_min");
        d.classes = int(s.integer("classes", d.classes, 1, 1000));
    }
}

namespace {

void readParticles(Section s, ScenarioDef& sc)
{
    ShapeDef& sh = sc.shapes;
    sh.shape = s.choiceOf("shape", sh.shape);
    if (sh.shape == ShapeKind::polygon) {
        sh.polygon = s.choiceOf("polygon", sh.polygon);
        sh.sides = int(s.integer("sides", sh.sides, 3, 8));
        sh.elongation = s.number("elongation", sh.elongation, 1.0, 4.0, "[1, 4]");
        sh.angularity = s.number("angularity", sh.angularity, 0.0, 0.9, "[0, 0.9]");
        sh.polygon_fraction = s.number("polygon_fraction", sh.polygon_fraction, 0.0, 1.0, "[0, 1]");
    } else {
        for (const char* k : {"polygon", "sides", "elongation", "angularity", "polygon_fraction"}) s.onlyWhen(k, "shape = \"polygon\"", "shape");
    }
    sh.body = s.choiceOf("body", sh.body);
    if (sh.body == Body::sphere && sh.shape == ShapeKind::polygon)
        s.fail("body", "\"sphere\" is for round particles (allowed with shape = \"polygon\": disc)");
    readSizes(s, sc.sizes);
    FillDef& f = sc.fill;
    f.method = s.choiceOf("fill", f.method);
    if (f.method == FillMethod::pour) {
        // [pour] says how much: its mass or level.
        for (const char* k : {"count", "fill_height", "layers", "fill_top", "fill_region"}) s.onlyWhen(k, "fill = \"lattice\" or \"layers\"", "fill");
        if (sh.shape != ShapeKind::disc) s.fail("fill", "\"pour\" pours discs only (allowed with shape = \"disc\")");
        if (sh.body == Body::sphere) s.fail("fill", "\"pour\" pours discs only, not yet spheres (allowed with body = \"sphere\": lattice, layers)");
    } else {
        f.count = int(s.integer("count", 0, 0, 10'000'000));
        f.fill_height_m = s.quantity("fill_height", Dim::length, 0, 0, 1e3, ">= 0 mm");
        if (f.count == 0 && f.fill_height_m == 0) f.count = 2800;
        if (f.count > 0 && f.fill_height_m > 0) s.fail("fill_height", "give either count or fill_height, not both");
        f.layers = int(s.integer("layers", f.layers, 1, 1000));
        f.fill_top_m = s.quantity("fill_top", Dim::length, 0, 0, 1e3, ">= 0 mm (0: automatic)");
        f.region = s.points("fill_region");
        if (s.has("fill_region") && f.region.size() < 3)
            s.fail("fill_region", fmt::format("{} points (allowed: a polygon of 3 or more)", f.region.size()));
        if (s.has("fill_region") && s.has("fill_top")) s.fail("fill_top", "give fill_top or fill_region, not both");
    }
    f.packing_fraction = s.number("packing_fraction", f.packing_fraction, 0.1, 0.907, "[0.1, 0.907]");
    readFamilies(s, sc);
    s.finish();
}

/// The keys of a hold's dimensions (container.type = ContainerType::hold without a points list).
constexpr const char* kHoldDimensionKeys[] = {"breadth", "depth", "double_bottom", "hopper_breadth", "hopper_angle",
                                              "topside_breadth", "topside_angle", "hatch_width", "coaming_height"};

/// type = "hold": from the ship's dimensions, or the section as a list of points.
void readHold(Section& s, ContainerDef& c)
{
    c.hold_from_points = s.has("points");
    if (c.hold_from_points) {
        for (const char* k : kHoldDimensionKeys) s.onlyWhen(k, "no points list (points replace the dimensions)");
        c.outline = s.points("points");
        // A closed polyline repeats its first point; an open one is closed by its top for the fill.
        const bool closed = c.outline.size() > 2 && (c.outline.front() - c.outline.back()).norm() == 0;
        if (closed) c.outline.pop_back();
        if (c.outline.size() < 3) s.fail("points", "a hold section needs at least 3 points");
        const size_t plates = c.outline.size() - (closed ? 0 : 1);
        std::vector<std::string> names = s.texts("names");
        if (!names.empty() && names.size() != plates)
            s.fail("names", fmt::format("{} names for {} plates (allowed: one per plate, or none)", names.size(), plates));
        for (size_t k = 0; k < plates; ++k) {
            const Vec2& a = c.outline[k];
            const Vec2& b = c.outline[(k + 1) % c.outline.size()];
            if ((b - a).norm() <= 0) s.fail("points", fmt::format("points {} and {} coincide", k, k + 1));
            c.segments.push_back({names.empty() ? fmt::format("plate{}", k) : names[k], a, b, {}});
        }
        return;
    }
    s.onlyWhen("names", "a points list");
    HoldDimensions& d = c.hold;
    d.breadth_m = s.quantity("breadth", Dim::length, 0.4, 1e-6, 1e3, "> 0 m");
    d.depth_m = s.quantity("depth", Dim::length, 0.4, 1e-6, 1e3, "> 0 m");
    d.double_bottom_m = s.quantity("double_bottom", Dim::length, 0, 0, 1e3, ">= 0 m");
    d.hopper_breadth_m = s.quantity("hopper_breadth", Dim::length, 0.2 * d.breadth_m, 0, 1e3, ">= 0 m, below half the breadth");
    d.hopper_angle_rad = s.quantity("hopper_angle", Dim::angle, 40 * kDeg, 1 * kDeg, 89 * kDeg, "1 to 89 deg");
    d.topside_breadth_m = s.quantity("topside_breadth", Dim::length, 0.2 * d.breadth_m, 0, 1e3, ">= 0 m, below half the breadth");
    d.topside_angle_rad = s.quantity("topside_angle", Dim::angle, 30 * kDeg, 1 * kDeg, 89 * kDeg, "1 to 89 deg");
    d.hatch_width_m = s.quantity("hatch_width", Dim::length, d.breadth_m - 2 * d.topside_breadth_m, 1e-6, 1e3,
                                 "> 0 m, at most breadth - 2 topside_breadth");
    d.coaming_height_m = s.quantity("coaming_height", Dim::length, 0, 0, 1e3, ">= 0 m");
    if (const auto problem = holdProblem(d)) s.fail(problem->key, problem->message);
    c.segments = holdPlates(d);
    c.outline = holdOutline(d);
}

void readContainer(Section s, ContainerDef& c, const std::vector<NamedMaterial>& materials)
{
    c.type = s.choiceOf("type", c.type);
    if (c.type == ContainerType::box) {
        c.width_m = s.quantity("width", Dim::length, c.width_m, 1e-6, 1e3, "> 0 mm");
        c.height_m = s.quantity("height", Dim::length, c.height_m, 1e-6, 1e3, "> 0 mm");
        c.top = s.flag("top", c.top);
        s.onlyWhen("walls", "type = \"segments\"");
    } else {
        for (const char* k : {"width", "height", "top"}) s.onlyWhen(k, "type = \"box\"", "type");
    }
    if (c.type != ContainerType::hold) {
        for (const char* k : kHoldDimensionKeys) s.onlyWhen(k, "type = \"hold\"");
        for (const char* k : {"points", "names"}) s.onlyWhen(k, "type = \"hold\"");
    }
    if (c.type == ContainerType::hold) {
        s.onlyWhen("walls", "type = \"segments\"");
        readHold(s, c);
    } else if (c.type == ContainerType::segments) {
        for (Section w : s.sections("walls")) {
            WallDef wd;
            wd.name = w.text("name", fmt::format("wall{}", c.segments.size()));
            wd.p0 = w.point("from", Vec2::Zero());
            wd.p1 = w.point("to", Vec2::Zero());
            if ((wd.p1 - wd.p0).norm() <= 0) w.fail("to", "a wall needs two different end points");
            w.finish();
            c.segments.push_back(wd);
        }
        if (c.segments.empty()) s.fail("walls", "type = \"segments\" needs at least one [[container.walls]]");
    }
    c.sink_below_m = s.quantity("sink_below", Dim::length, c.sink_below_m, -1e3, 1e3, "-1000 m to 1000 m");
    std::vector<std::string> walls;
    if (c.type == ContainerType::box) walls = {"bottom", "left", "right"};
    if (c.type == ContainerType::box && c.top) walls.push_back("top");
    for (const WallDef& w : c.segments) walls.push_back(w.name);
    readWallMaterials(s, c, walls, materials);
    s.finish();
}

void readRules(Section s, RulesDef& r)
{
    r.repose_angle_rad = s.quantity("repose_angle", Dim::angle, r.repose_angle_rad, 0, 89 * kDeg, "0 to 89 deg");
    s.finish();
}

void readProcedure(Section s, ProcedureDef& p, const ScenarioDef& sc)
{
    p.settle_energy_j_m = s.quantity("settle_energy", Dim::energy_per_length, p.settle_energy_j_m, 0, 1e3, ">= 0 J/m per particle");
    p.settle_check_s = s.quantity("settle_check", Dim::time, p.settle_check_s, 1e-6, 1e3, "> 0 s");
    p.settle_min_s = s.quantity("settle_min", Dim::time, p.settle_min_s, 0, 1e6, ">= 0 s");
    p.settle_max_s = s.quantity("settle_max", Dim::time, p.settle_max_s, 0, 1e6, ">= 0 s");
    p.run_after_s = s.quantity("run_after", Dim::time, p.run_after_s, 0, 1e6, ">= 0 s");
    p.end = s.choiceOf("end", p.end);
    p.start_from = s.text("start_from", "");
    if (!p.start_from.empty()) {
        std::error_code ec;
        if (std::filesystem::is_directory(p.start_from, ec)) p.start_from = (std::filesystem::path(p.start_from) / kFillStateFile).string();
        if (!std::filesystem::is_regular_file(p.start_from, ec))
            s.fail("start_from", fmt::format("{}: no such file (a run with output.fill_state = true writes {} into its folder "
                                             "when its fill has settled)", p.start_from, kFillStateFile));
    }
    for (Section e : s.sections("events")) {
        EventDef ev;
        const std::string type = e.choice("type", "", {"remove_wall", "tilt", "trim"});
        ev.at_s = e.quantity("at", Dim::time, 0, 0, 1e6, ">= 0 s after settling");
        if (type != "trim") e.onlyWhen("level", "type = \"trim\"");
        if (type == "trim") {
            if (!e.has("level")) e.fail("level", "required with type = \"trim\" (the height above which particles are taken out)");
            ev.what = TrimEvent{e.quantity("level", Dim::length, 0, -1e3, 1e3, "-1000 m to 1000 m")};
            for (const char* k : {"wall", "angle", "duration", "method", "pivot"}) e.onlyWhen(k, "type = \"remove_wall\" or \"tilt\"");
        } else if (type == "remove_wall") {
            RemoveWallEvent r{e.text("wall", "")};
            bool known = false;
            for (const WallDef& w : containerWalls(sc)) known |= w.name == r.wall;
            if (!known) e.fail("wall", fmt::format("no wall named \"{}\" in the container", r.wall));
            for (const char* k : {"angle", "duration", "method", "pivot"}) e.onlyWhen(k, "type = \"tilt\"");
            ev.what = r;
        } else {
            e.onlyWhen("wall", "type = \"remove_wall\"");
            TiltEvent t;
            t.angle_rad = e.quantity("angle", Dim::angle, 0, -M_PI / 2, M_PI / 2, "-90 to 90 deg");
            t.duration_s = e.quantity("duration", Dim::time, t.duration_s, 1e-6, 1e6, "> 0 s");
            t.method = e.choiceOf("method", t.method);
            if (e.has("pivot")) t.pivot = e.point("pivot", Vec2::Zero());
            ev.what = t;
        }
        e.finish();
        p.events.push_back(ev);
    }
    s.finish();
}

void readSensors(Section s, SensorsDef& d)
{
    d.walls.bins = int(s.integer("bins", d.walls.bins, 1, 100000));
    d.walls.bin_length_m = s.quantity("bin_length", Dim::length, 0, 0, 1e3, ">= 0 mm (0: use bins)");
    d.walls.thickness_m = s.quantity("thickness", Dim::length, d.walls.thickness_m, 1e-9, 1e3, "> 0 m");
    d.window_s = s.quantity("window", Dim::time, d.window_s, 0, 1e6, ">= 0 s");
    s.finish();
}

void readOutput(Section s, OutputDef& o)
{
    o.series_every_s = s.quantity("series_every", Dim::time, o.series_every_s, 1e-9, 1e6, "> 0 s");
    o.frame_every_s = s.quantity("frame_every", Dim::time, o.frame_every_s, 0, 1e6, ">= 0 s (0: final frame only)");
    o.vtk = s.flag("vtk", o.vtk);
    o.pictures = s.flag("pictures", o.pictures);
    o.color_by = s.choice("color_by", o.color_by, {"speed", "contact_count", "locked", "radius", "force"});
    o.checkpoint_every_s = s.quantity("checkpoint_every", Dim::time, o.checkpoint_every_s, 0, 1e6, ">= 0 s (0: on a signal only)");
    o.progress_every_s = int(s.integer("progress_every", o.progress_every_s, 1, 3600));
    o.surface_bin_m = s.quantity("surface_bin", Dim::length, 0, 0, 1e3, ">= 0 mm (0: two largest diameters)");
    o.energy = s.flag("energy", o.energy);
    o.max_disk_bytes = 1e6 * s.number("max_disk_mb", o.max_disk_bytes / 1e6, 1e-3, 1e9, "0.001 to 1e9 MB");
    o.fill_state = s.flag("fill_state", o.fill_state);
    s.finish();
}

void readShift(Section s, ScenarioDef& sc)
{
    ShiftDef& d = sc.shift;
    d.detect = s.flag("detect", d.detect);
    if (!d.detect) {
        for (const char* k : {"displacement", "mass_fraction", "sustain", "sample_every", "end_run"}) s.onlyWhen(k, "detect = true");
        s.finish();
        return;
    }
    const bool tilted = std::any_of(sc.procedure.events.begin(), sc.procedure.events.end(),
                                    [](const EventDef& e) { return e.tilt() != nullptr; });
    if (!tilted && !sc.motion.active)
        s.fail("detect", "needs a tilt or a ship motion: add a [[procedure.events]] with type = \"tilt\", or a [motion]");
    // The detector follows every particle from the tilt's start (a motion's: the events' time 0):
    // a trim after it would take particles out from under it (the run would stop on the
    // detector's particle count).
    double tilt_start = sc.motion.active ? 0.0 : INFINITY;
    for (const EventDef& e : sc.procedure.events)
        if (e.tilt()) tilt_start = std::min(tilt_start, e.at_s);
    for (const EventDef& e : sc.procedure.events)
        if (e.trim() && e.at_s > tilt_start)
            s.fail("detect", fmt::format("a trim event at {:g} s comes after the {} starts at {:g} s (allowed: "
                                         "trims up to its start)", e.at_s, sc.motion.active ? "motion" : "tilt", tilt_start));
    ShiftCriterion& c = d.criterion;
    c.displacement_d = s.number("displacement", c.displacement_d, 1e-3, 100, "[0.001, 100] median diameters");
    c.mass_fraction = s.number("mass_fraction", c.mass_fraction, 1e-6, 1, "[1e-6, 1]");
    c.sustain_s = s.quantity("sustain", Dim::time, c.sustain_s, 0, 1e3, "0 to 1000 s");
    c.sample_every_s = s.quantity("sample_every", Dim::time, c.sample_every_s, 1e-6, 10, "1 us to 10 s");
    d.end_run = s.flag("end_run", d.end_run);
    s.finish();
}

void readTimeStep(Section s, WorldDef& w)
{
    w.time_step_safety = s.number("safety", w.time_step_safety, 1e-6, 1, "(0, 1]");
    w.time_step_s = s.quantity("value", Dim::time, 0, 1e-15, 1, "> 0 s (omit to use safety x critical)");
    w.max_overlap_fraction = s.number("max_overlap", w.max_overlap_fraction, 1e-3, 1, "[0.001, 1] of the smaller radius");
    s.finish();
}

/// The body against the normal law: Hertz's point contact is the spheres', the line contact the
/// discs'. Spheres spread a wall's force over one layer: sensors.thickness defaults to the
/// diameter of the mean-area sphere, 2 sqrt(<r^2>), so pressures stay in Pa.
void checkBody(ScenarioDef& sc, const Section& contact, const Section& sensors)
{
    const std::string& normal = sc.world.contact.normal;
    if (sc.shapes.body == Body::sphere) {
        if (normal == "hertz_line")
            contact.fail("normal", "\"hertz_line\" is the line contact of cylinders (allowed with particles.body = \"sphere\": hertz, hooke)");
        if (!sensors.has("thickness")) sc.sensors.walls.thickness_m = 2.0 * std::sqrt(meanSquaredRadius(sc.sizes));
    } else if (normal == "hertz") {
        contact.fail("normal", "\"hertz\" is the point contact of spheres: needs particles.body = \"sphere\" (the line "
                               "contact of discs has no closed-form Hertz stiffness; allowed with discs: hertz_line, hooke)");
    }
}

/// The keys that name files (motion.file, procedure.start_from), relative to the file they are
/// written in (or, from --set, to the working folder), made absolute, so that the run folder's
/// scenario.toml (resume) names the same files.
void absolutePaths(toml::table& root, const Origins& origins)
{
    for (const char* key : {"motion.file", "procedure.start_from"}) {
        toml::node* n = root.at_path(key).node();
        if (!n || !n->is_string() || n->as_string()->get().empty()) continue;
        std::string& file = n->as_string()->get();
        if (std::filesystem::path(file).is_absolute()) continue;
        const auto it = origins.where.find(key);  // "path:line" or "path (--set)"
        std::filesystem::path dir;
        if (it != origins.where.end() && !Origins::isSetPlace(it->second))
            dir = std::filesystem::path(it->second.substr(0, it->second.rfind(':'))).parent_path();
        file = std::filesystem::absolute(dir / file).lexically_normal().string();
    }
}

/// The merged table as TOML, less the keys the reader passed over (a base's, or the file's own
/// made moot by a --set choice): read back on its own (the run folder's copy, `resume`), it has
/// no base and no --set to excuse them.
std::string resolvedToml(toml::table root, const Origins& origins)
{
    for (const std::string& key : origins.ignored) {
        toml::table* t = &root;
        size_t a = 0;
        for (size_t b; t && (b = key.find('.', a)) != std::string::npos; a = b + 1) t = (*t)[key.substr(a, b - a)].as_table();
        if (t) t->erase(key.substr(a));
    }
    std::ostringstream out;
    out << root << "\n";
    return out.str();
}

} // namespace

ScenarioDef loadScenario(const std::string& path, const std::vector<std::string>& overrides,
                         std::string* resolved_toml)
{
    auto origins = std::make_shared<Origins>();
    origins->file = path;
    toml::table root = parseWithBase(path, 0, *origins);
    for (const std::string& kv : overrides) applyOverride(root, path, kv, *origins);
    absolutePaths(root, *origins);
    ScenarioDef sc;
    sc.file = path;
    Section top(&root, "", origins);
    top.text("base", ""); // taken out by parseWithBase; known, so that a misspelling is named as such
    sc.title = top.text("title", path);
    sc.seed = uint64_t(top.integer("seed", 1, 0, INT64_MAX));
    sc.world.gravity_m_s2 = Vec2(0, -top.quantity("gravity", Dim::acceleration, 9.81, 0, 1e4, "0 to 10000 m/s2"));
    Section material = top.section("material"), contact = top.section("contact"), particles = top.section("particles"),
            container = top.section("container"), procedure = top.section("procedure"), sensors = top.section("sensors"),
            output = top.section("output"), time_step = top.section("time_step"), rules = top.section("rules"),
            pour = top.section("pour"), motion = top.section("motion"), shift = top.section("shift"),
            materials = top.section("materials");
    std::vector<Section> material_pairs = top.sections("material_pairs");
    const bool has_motion = top.has("motion");
    std::vector<Section> expect = top.sections("expect");
    // Unknown top-level keys first: a misspelt base or section makes the keys it should have
    // brought look wrong, and the misspelling is the problem to report.
    top.finish();
    readMaterial(material, sc.world.material, sc.world.wall_material);
    readContact(contact, sc.world.contact);
    readMaterials(materials, std::move(material_pairs), sc);
    readParticles(particles, sc);
    readContainer(container, sc.container, scenarioMaterials(sc));
    readPour(pour, sc);
    readProcedure(procedure, sc.procedure, sc);
    readSensors(sensors, sc.sensors);
    checkBody(sc, contact, sensors);
    readOutput(output, sc.output);
    readTimeStep(time_step, sc.world);
    readRules(rules, sc.rules);
    if (has_motion) {
        bool tilts = false;
        for (const EventDef& e : sc.procedure.events) tilts |= e.tilt() != nullptr;
        sc.motion = readMotion(motion, containerBottomCentre(sc), tilts);
    }
    readShift(shift, sc);  // after the motion: the detector follows a tilt or the motion
    std::vector<std::string> wall_names;
    for (const WallDef& w : containerWalls(sc)) wall_names.push_back(w.name);
    sc.expect = readExpectations(std::move(expect), wall_names);
    // Cross-checks that need several sections: the law (its own messages) and the fill.
    try {
        const ContactLaw law = scenarioLaw(sc);
        const Particles p = sc.fill.method == FillMethod::pour ? pourSizeSample(sc) : scenarioParticles(sc);
        // The same check the World makes, here so that the message can name the file.
        chooseTimeStep(sc.world.time_step_s, sc.world.time_step_safety, criticalTimeStep(law, p, wallMaterials(containerWalls(sc))));
    } catch (const InputError& e) {
        throw InputError(fmt::format("{}: {}", path, e.what()));
    }
    if (resolved_toml) *resolved_toml = resolvedToml(root, *origins);
    return sc;
}

} // namespace oh
