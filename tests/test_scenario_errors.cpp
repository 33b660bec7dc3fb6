// Bad scenario files: each gives one clear error naming the file, the line, the key and the
// allowed range, as an InputError (exit code 2 from the command line).
#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "errors.h"
#include "scenario/scenario.h"
#include "temp_scenario.h"

using namespace oh;

namespace {

struct BadCase {
    const char* toml;
    const char* expect;  ///< substring of the message
};

const BadCase kBad[] = {
    {"[contact]\nfrction_particle = \"34 deg\"\n", ":2: contact.frction_particle: unknown key"},
    {"[particles]\nradius_min = 3\n", ":2: particles.radius_min: missing unit"},
    {"[particles]\nradius_min = \"3\"\n", "particles.radius_min: missing unit (allowed: m, cm, mm, um)"},
    {"[particles]\nradius_min = \"3 mN\"\n", "particles.radius_min: unknown unit 'mN' (allowed: m, cm, mm, um)"},
    {"[particles]\nradius_min = \"-3 mm\"\n", "particles.radius_min: \"-3 mm\" is out of range (allowed: > 0 mm)"},
    {"[particles]\nradius_min = \"6 mm\"\n", "particles.radius_max: is smaller than radius_min"},
    {"[contact]\nfriction_particle = \"90 deg\"\n", ":2: contact.friction_particle: \"90 deg\" is out of range (allowed: [0, 90) deg)"},
    {"[contact]\nfriction_wall = \"-1 deg\"\n", "contact.friction_wall: \"-1 deg\" is out of range (allowed: [0, 90) deg)"},
    {"[contact]\nrolling = \"sds\"\n", "contact.rolling: unknown value \"sds\" (allowed: none, paper_reduced, paper_literal, constant_torque, epsd)"},
    {"[contact]\ndamping_ratio = \"1\"\n", "contact.damping_ratio: expected a plain number"},
    {"[contact]\nslip_reset = 3\n", "contact.slip_reset: expected a string"},
    {"[output]\nenergy = 1\n", ":2: output.energy: expected true or false"},
    {"[output]\nmax_disk_mb = 0\n", ":2: output.max_disk_mb: 0 is out of range (allowed: 0.001 to 1e9 MB)"},
    {"[contact]\nrolling_friction = 0.2\n",
     ":2: contact.rolling_friction: valid only with rolling = \"constant_torque\" or \"epsd\""},
    {"[contact]\nnormal = \"hooke\"\n", "contact.normal_stiffness: required with normal = \"hooke\""},
    {"[contact]\nnormal = \"hooke\"\nnormal_stiffness = \"-4 Pa\"\n", "contact.normal_stiffness: \"-4 Pa\" is out of range"},
    {"[contact]\nstiffness_ratio = -1\n", "contact.stiffness_ratio: -1 is out of range (allowed: [1e-6, 10]; absent: Mindlin's 2(1-nu)/(2-nu))"},
    {"[time_step]\nvalue = \"1 s\"\n", "is unstable: the critical step is"},
    {"[time_step]\nsafety = 2.0\n", "time_step.safety: 2 is out of range (allowed: (0, 1])"},
    {"[particles]\ncount = 100000\n", "particles.count = 100000: more particles than fit"},
    {"[particles]\ncount = -5\n", "particles.count: -5 is out of range"},
    {"[particles]\ncount = 10\nfill_height = \"100 mm\"\n", "particles.fill_height: give either count or fill_height, not both"},
    {"[material]\nyoungs_modulus = \"0 Pa\"\n", "material.youngs_modulus: \"0 Pa\" is out of range"},
    {"[material]\npoisson_ratio = 0.5\n", "material.poisson_ratio: 0.5 is out of range (allowed: (-1, 0.5))"},
    {"[container]\ntype = \"segments\"\n", "container.walls: type = \"segments\" needs at least one [[container.walls]]"},
    {"[container]\ntype = \"segments\"\n[[container.walls]]\nfrom = [\"0 mm\", \"0 mm\"]\nto = [\"100 mm\", \"0 mm\"]\n",
     "the walls enclose no room for particles"},
    {"[container]\nwidth = \"400\"\n", "container.width: missing unit"},
    {"[[procedure.events]]\ntype = \"remove_wall\"\nwall = \"front\"\n", "procedure.events[0].wall: no wall named \"front\""},
    {"[[procedure.events]]\ntype = \"explode\"\n", "procedure.events[0].type: unknown value \"explode\" (allowed: remove_wall, tilt, trim)"},
    {"[[procedure.events]]\ntype = \"tilt\"\nangle = \"120 deg\"\n", "procedure.events[0].angle: \"120 deg\" is out of range (allowed: -90 to 90 deg)"},
    {"[sensors]\nbins = 0\n", "sensors.bins: 0 is out of range (allowed: 1 to 100000)"},
    {"[particles]\nradii = [\"3 mm\", \"4 mm\"]\nfractions = [0.5]\n", "particles.fractions: 1 fractions for 2 radii"},
    {"[particles]\nradii = [\"3 mm\", \"4 mm\"]\nfractions = [0.5, 0.6]\n", "particles.fractions: sum to 1.1 (allowed: 1)"},
    {"[output]\ncolor_by = \"temperature\"\n", "output.color_by: unknown value \"temperature\""},
    {"title = \"x\"\n[contact\n", ":2: TOML syntax error"},
    {"gravity = \"9.81 m/s\"\n", "gravity: unknown unit 'm/s' (allowed: m/s2, g (9.80665 m/s2))"},
    // Materials: names, their keys' ranges, families and walls (scenarios/README.md, "Materials").
    {"[particles]\nmaterial = \"granite\"\n", ":2: particles.material: unknown material \"granite\" (allowed: default)"},
    {"[materials.ore]\n[particles]\nmaterial = \"default_wall\"\n", "particles.material: unknown material \"default_wall\" (allowed: default, ore)"},
    {"[materials.ore]\nyoungs_modulus = \"0 Pa\"\n", ":2: materials.ore.youngs_modulus: \"0 Pa\" is out of range (allowed: 1 Pa to 10000 GPa)"},
    {"[materials.ore]\nfriction = \"95 deg\"\n", "materials.ore.friction: \"95 deg\" is out of range (allowed: [0, 90) deg)"},
    {"[materials.ore]\nrestitution = 0.5\n", ":2: materials.ore.restitution: valid only with damping = \"restitution\""},
    {"[materials.default]\ndensity = \"1 t/m3\"\n", "materials.default: is the name of a default material"},
    {"[materials.ore]\n[[particles.family]]\nmaterial = \"ore\"\nfraction = 0.5\n",
     ":4: particles.family[0].fraction: the families' fractions sum to 0.5 (allowed: 1)"},
    {"[[particles.family]]\nfraction = 1.0\n", "particles.family[0].material: required"},
    {"[materials.ore]\n[particles]\nmaterial = \"ore\"\n[[particles.family]]\nmaterial = \"ore\"\nfraction = 1.0\n",
     "particles.material: valid only with no [[particles.family]]"},
    {"[materials.steel]\n[container.wall_materials]\nfront = \"steel\"\n",
     ":3: container.wall_materials.front: no wall named \"front\" in the container (allowed: bottom, left, right)"},
    {"[container]\nwall_material = \"steel\"\n", ":2: container.wall_material: unknown material \"steel\" (allowed: default, default_wall)"},
    {"[[material_pairs]]\nmaterials = [\"default\"]\n", ":2: material_pairs[0].materials: 1 names (allowed: two"},
    {"[[material_pairs]]\nmaterials = [\"default\", \"default_wall\"]\nfriction = \"20 deg\"\n[[material_pairs]]\nmaterials = [\"default_wall\", \"default\"]\n",
     "material_pairs[1].materials: the pair \"default_wall\", \"default\" is given twice"},
    // The first real problem: a typo is named even when a key it left at its default then fails.
    {"[particles]\nradius_min = \"6 mm\"\nradius_mx = \"8 mm\"\n",
     ":3: particles.radius_mx: unknown key (did you mean radius_max?); because of it particles.radius_max kept its default, "
     "and then: "},
    {"bsae = \"static_box.toml\"\n[[procedure.events]]\ntype = \"remove_wall\"\nwall = \"gate\"\n",
     ":1: bsae: unknown key (did you mean base?)"},
    {"[particle]\ncount = 10\n[particles]\nradius_min = \"6 mm\"\n", ":1: particle: unknown key (did you mean particles?)"},
    {"[contact]\nfrction_particle = \"34 deg\"\n", "contact.frction_particle: unknown key (did you mean friction_particle?)"},
    // A key valid in another context says which.
    {"[particles]\nsides = 5\n", ":2: particles.sides: valid only with shape = \"polygon\""},
    {"[contact]\nnormal_stiffness = \"1e6 Pa\"\n", ":2: contact.normal_stiffness: valid only with normal = \"hooke\""},
    {"[particles]\nradii = [\"3 mm\"]\nfractions = [1.0]\nclasses = 3\n", "particles.classes: valid only with no radii list"},
    {"[[container.walls]]\nfrom = [\"0 mm\", \"0 mm\"]\nto = [\"1 mm\", \"0 mm\"]\n",
     "container.walls: valid only with type = \"segments\""},
    {"[[procedure.events]]\ntype = \"remove_wall\"\nwall = \"right\"\nangle = \"5 deg\"\n",
     "procedure.events[0].angle: valid only with type = \"tilt\""},
    // Hold sections: impossible geometry names the key and the allowed range.
    {"[container]\ntype = \"hold\"\nhopper_breadth = \"250 mm\"\n",
     ":3: container.hopper_breadth: 0.25 m leaves no inner bottom (allowed: 0 to below half the breadth, 0.2 m)"},
    {"[container]\ntype = \"hold\"\ntopside_breadth = \"200 mm\"\n",
     "container.topside_breadth: 0.2 m meets the other topside tank (allowed: 0 to below half the breadth, 0.2 m)"},
    {"[container]\ntype = \"hold\"\nhopper_angle = \"95 deg\"\n", "container.hopper_angle: \"95 deg\" is out of range (allowed: 1 to 89 deg)"},
    {"[container]\ntype = \"hold\"\nhopper_angle = \"80 deg\"\n",
     "container.hopper_angle: the hopper rises 0.4537 m, above the deck at 0.4 m (allowed: hopper_breadth tan(hopper_angle) < depth)"},
    {"[container]\ntype = \"hold\"\ntopside_angle = \"80 deg\"\n",
     "container.topside_angle: the topside tank reaches 0.4537 m below the deck, down to the hopper or below it (allowed: "
     "topside_breadth tan(topside_angle) < 0.3329 m"},
    {"[container]\ntype = \"hold\"\nhatch_width = \"300 mm\"\n",
     "container.hatch_width: 0.3 m is wider than the deck between the topside tanks (allowed: above 0 to breadth - 2 topside_breadth = 0.24 m)"},
    {"[container]\ntype = \"hold\"\ndepth = \"0 m\"\n", "container.depth: \"0 m\" is out of range (allowed: > 0 m)"},
    {"[container]\nbreadth = \"1 m\"\n", ":2: container.breadth: valid only with type = \"hold\""},
    {"[container]\ntype = \"hold\"\npoints = [[\"0 mm\", \"0 mm\"], [\"1 mm\", \"0 mm\"]]\n",
     "container.points: a hold section needs at least 3 points"},
    {"[container]\ntype = \"hold\"\npoints = [[\"0 mm\", \"9 mm\"], [\"0 mm\", \"0\"], [\"9 mm\", \"0 mm\"]]\n",
     "container.points: point 1: missing unit"},
    {"[container]\ntype = \"hold\"\npoints = [[\"0 mm\", \"9 mm\"], [\"0 mm\", \"0 mm\"], [\"9 mm\", \"0 mm\"]]\nnames = [\"a\"]\n",
     "container.names: 1 names for 2 plates (allowed: one per plate, or none)"},
    {"[container]\ntype = \"hold\"\npoints = [[\"0 mm\", \"9 mm\"], [\"0 mm\", \"0 mm\"], [\"9 mm\", \"0 mm\"]]\nbreadth = \"1 m\"\n",
     "container.breadth: valid only with no points list"},
    {"[rules]\nrepose_angle = \"95 deg\"\n", ":2: rules.repose_angle: \"95 deg\" is out of range (allowed: 0 to 89 deg)"},
    {"[rules]\nrepose = \"30 deg\"\n", ":2: rules.repose: unknown key"},
    {"[particles]\nfill_region = [[\"0 mm\", \"0 mm\"], [\"10 mm\", \"0 mm\"]]\n",
     ":2: particles.fill_region: 2 points (allowed: a polygon of 3 or more)"},
    {"[particles]\nfill_region = [[\"0 mm\", \"0 mm\"], [\"10 mm\"]]\n", "particles.fill_region: point 1: expected a point"},
    // Pouring, trimming, the surface profile.
    {"[particles]\nfill = \"pour\"\n[pour]\nmass = \"10 kg/m\"\n",
     "pour.flow: give flow (kg/(m s)) or particle_rate (1/s), one of the two"},
    {"[particles]\nfill = \"pour\"\n[pour]\nflow = \"10 kg/(m s)\"\n", "pour.mass: give mass (kg/m) and/or level (m)"},
    {"[particles]\nfill = \"pour\"\n[pour]\nflow = \"10 kg/(m s)\"\nmass = \"500 kg/m\"\n",
     "pour.mass: \"500 kg/m\" is out of range (allowed: > 0 kg/m, up to 442.8 kg/m: what the container holds at packing fraction 0.82)"},
    {"[particles]\nfill = \"pour\"\n[pour]\nflow = \"1e4 kg/(m s)\"\nmass = \"10 kg/m\"\n",
     ":4: pour.flow: \"1e4 kg/(m s)\" is out of range (allowed: > 0, up to "},
    {"[particles]\nfill = \"pour\"\n[pour]\nflow = \"10 kg/m\"\nmass = \"10 kg/m\"\n",
     "pour.flow: unknown unit 'kg/m' (allowed: kg/(m s), t/(m h))"},
    {"[particles]\nfill = \"pour\"\n[pour]\nflow = \"10 kg/(m s)\"\nmass = \"10 kg/m\"\nspout = [\"390 mm\", \"400 mm\"]\n",
     "pour.spout: x = 390 mm is out of range (allowed: 20 to 380 mm: the mouth within the container)"},
    {"[particles]\nfill = \"pour\"\n[pour]\nflow = \"10 kg/(m s)\"\nlevel = \"500 mm\"\n",
     "pour.level: \"500 mm\" is out of range (allowed: up to the spout's height, 450 mm)"},
    {"[particles]\nfill = \"pour\"\n[pour]\nflow = \"10 kg/(m s)\"\nmass = \"10 kg/m\"\ntraverse_speed = \"1 m/s\"\n",
     "pour.traverse_speed: valid only with traverse_to (a moving spout)"},
    {"[particles]\nfill = \"pour\"\ncount = 10\n", ":3: particles.count: valid only with fill = \"lattice\" or \"layers\""},
    {"[particles]\nfill = \"pour\"\nshape = \"polygon\"\n", "particles.fill: \"pour\" pours discs only"},
    {"[pour]\nflow = \"10 kg/(m s)\"\n", ":2: pour.flow: valid only with particles.fill = \"pour\""},
    {"[[procedure.events]]\ntype = \"trim\"\n", "procedure.events[0].level: required with type = \"trim\""},
    {"[[procedure.events]]\ntype = \"trim\"\nlevel = \"100 mm\"\nwall = \"left\"\n",
     "procedure.events[0].wall: valid only with type = \"remove_wall\" or \"tilt\""},
    {"[[procedure.events]]\ntype = \"tilt\"\nlevel = \"100 mm\"\n", "procedure.events[0].level: valid only with type = \"trim\""},
    {"[output]\nsurface_bin = \"-1 mm\"\n", "output.surface_bin: \"-1 mm\" is out of range (allowed: >= 0 mm (0: two largest diameters))"},
    // Ship motion.
    {"[motion]\nframe = \"ship\"\n", ":2: motion.frame: unknown value \"ship\" (allowed: hold, inertial)"},
    {"[motion]\nframe = \"hold\"\n", "motion.roll: a [motion] needs [[motion.roll]]"},
    {"[motion]\n[[motion.roll]]\namplitude = \"100 deg\"\nperiod = \"10 s\"\n",
     ":3: motion.roll[0].amplitude: \"100 deg\" is out of range (allowed: -90 to 90 deg)"},
    {"[motion]\n[[motion.heave]]\namplitude = \"1 m\"\n", "motion.heave[0].period: required"},
    {"[motion]\n[[motion.sway]]\namplitude = \"1 deg\"\nperiod = \"10 s\"\n",
     "motion.sway[0].amplitude: unknown unit 'deg' (allowed: m, cm, mm, um)"},
    {"[motion]\nbreadth = \"45 m\"\n", ":2: motion.breadth: valid only with design = \"csr\""},
    {"[motion]\ndesign = \"csr\"\nbreadth = \"45 m\"\ndepth = \"24 m\"\n", "motion.draught: required with design = \"csr\""},
    {"[motion]\ndesign = \"csr\"\nbreadth = \"45 m\"\ndepth = \"24 m\"\ndraught = \"30 m\"\n",
     ":5: motion.draught: 30 m exceeds the depth 24 m"},
    {"[motion]\ndesign = \"csr\"\nbreadth = \"45 m\"\ndepth = \"24 m\"\ndraught = \"18 m\"\n[[motion.roll]]\n"
     "amplitude = \"5 deg\"\nperiod = \"10 s\"\n", "motion.roll: valid only with design = \"none\""},
    {"[motion]\nscale = 2.0\n[[motion.heave]]\namplitude = \"1 m\"\nperiod = \"10 s\"\n",
     ":2: motion.scale: 2 is out of range (allowed: [1e-4, 1]: model length / full-scale length)"},
    {"[motion]\nfile = \"/nonexistent/motion.csv\"\n", ":2: motion.file: /nonexistent/motion.csv: cannot read the motion file"},
    {"[motion]\nfile = \"m.csv\"\n[[motion.heave]]\namplitude = \"1 m\"\nperiod = \"10 s\"\n",
     "motion.file: give either a motion file or harmonics"},
    {"[motion]\nramp = \"6 s\"\nduration = \"10 s\"\n[[motion.heave]]\namplitude = \"1 m\"\nperiod = \"10 s\"\n",
     ":2: motion.ramp: 6 s: the fade in and the fade out take more than the duration 10 s"},
    {"[motion]\n[[motion.heave]]\namplitude = \"1 m\"\nperiod = \"10 s\"\n[[procedure.events]]\ntype = \"tilt\"\n"
     "angle = \"5 deg\"\n", "motion.frame: a [motion] cannot be combined with tilt events"},
    // [shift]: the detector's keys.
    {"[shift]\nsustain = \"1 s\"\n", ":2: shift.sustain: valid only with detect = true"},
    {"[shift]\ndetect = true\n", ":2: shift.detect: needs a tilt or a ship motion: add a [[procedure.events]] with type = "
                                 "\"tilt\", or a [motion]"},
    {"[[procedure.events]]\ntype = \"tilt\"\n[shift]\ndetect = true\nmass_fraction = 0\n",
     ":5: shift.mass_fraction: 0 is out of range (allowed: [1e-6, 1])"},
    {"[[procedure.events]]\ntype = \"tilt\"\n[shift]\ndetect = true\nsustain = \"-1 s\"\n",
     "shift.sustain: \"-1 s\" is out of range (allowed: 0 to 1000 s)"},
    {"[[procedure.events]]\ntype = \"tilt\"\n[shift]\ndetect = true\ndisplacement = 200\n",
     "shift.displacement: 200 is out of range (allowed: [0.001, 100] median diameters)"},
    {"[[procedure.events]]\ntype = \"tilt\"\n[shift]\ndetect = true\nsample_every = \"0 s\"\n",
     "shift.sample_every: \"0 s\" is out of range (allowed: 1 us to 10 s)"},
    // [shift] beside the other features: no trim after the tilt or the motion has started.
    {"[motion]\n[[motion.heave]]\namplitude = \"1 m\"\nperiod = \"10 s\"\n[[procedure.events]]\ntype = \"trim\"\n"
     "level = \"100 mm\"\nat = \"2 s\"\n[shift]\ndetect = true\n",
     "shift.detect: a trim event at 2 s comes after the motion starts at 0 s"},
    {"[[procedure.events]]\ntype = \"tilt\"\nat = \"1 s\"\n[[procedure.events]]\ntype = \"trim\"\nlevel = \"100 mm\"\nat = \"2 s\"\n"
     "[shift]\ndetect = true\n", "shift.detect: a trim event at 2 s comes after the tilt starts at 1 s"},
    // Spheres and the Hertz / Mindlin laws: each law with its body and partners.
    {"[particles]\nbody = \"cube\"\n", ":2: particles.body: unknown value \"cube\" (allowed: disc, sphere)"},
    {"[particles]\nbody = \"sphere\"\n",
     "contact.normal: \"hertz_line\" is the line contact of cylinders (allowed with particles.body = \"sphere\": hertz, hooke)"},
    {"[particles]\nshape = \"polygon\"\nbody = \"sphere\"\n",
     ":3: particles.body: \"sphere\" is for round particles (allowed with shape = \"polygon\": disc)"},
    {"[particles]\nbody = \"sphere\"\nfill = \"pour\"\n", "particles.fill: \"pour\" pours discs only, not yet spheres"},
    {"[contact]\nnormal = \"hertz\"\ntangential = \"mindlin\"\n",
     ":2: contact.normal: \"hertz\" is the point contact of spheres: needs particles.body = \"sphere\""},
    {"[particles]\nbody = \"sphere\"\n[contact]\nnormal = \"hertz\"\n", "contact.tangential = \"linear_history\": not with normal = \"hertz\" (allowed: mindlin, none)"},
    {"[contact]\ntangential = \"mindlin\"\n", "contact.tangential = \"mindlin\": needs normal = \"hertz\" (normal is \"hertz_line\""},
    {"[particles]\nbody = \"sphere\"\n[contact]\nnormal = \"hertz\"\ntangential = \"mindlin\"\nrolling = \"epsd\"\n", "contact.rolling = \"epsd\": not with normal = \"hertz\" yet"},
    {"[particles]\nbody = \"sphere\"\n[contact]\nnormal = \"hertz\"\ntangential = \"mindlin\"\ndamping = \"restitution\"\ntangential_damping_ratio = 0.5\n",
     ":7: contact.tangential_damping_ratio: not with normal = \"hertz\" and damping = \"restitution\""},
    {"[contact]\nimpact_velocity = \"2 m/s\"\n", ":2: contact.impact_velocity: valid only with normal = \"hertz\""},
    {"[particles]\nbody = \"sphere\"\n[contact]\nnormal = \"hertz\"\ntangential = \"mindlin\"\nimpact_velocity = \"0 m/s\"\n", ":6: contact.impact_velocity: \"0 m/s\" is out of range (allowed: 1e-6 to 1e4 m/s)"},
    {"[particles]\nbody = \"sphere\"\n[contact]\nnormal = \"hertz\"\ntangential = \"mindlin\"\n[time_step]\nvalue = \"1e-3 s\"\n",
     "time_step.value = 0.001 s is unstable: the critical step is"},
};

std::string errorOf(const std::string& path, const std::vector<std::string>& sets = {})
{
    try {
        loadScenario(path, sets);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

} // namespace

TEST_CASE("a table of bad scenario files: each error names the file, the key and the allowed range")
{
    // Each file differs from the defaults (the paper's box) by its bad key alone.
    for (const BadCase& c : kBad) {
        const std::string path = writeTempScenario(c.toml);
        const std::string msg = errorOf(path);
        INFO("file:\n" << std::string(c.toml) << "message: " << msg);
        CHECK(msg.rfind(path, 0) == 0);  // starts with the file name
        CHECK(msg.find(c.expect) != std::string::npos);
        std::remove(path.c_str());
    }
    CHECK(sizeof kBad / sizeof kBad[0] >= 20);
}

TEST_CASE("--set overrides are checked like the file, and named as such")
{
    const std::string path = writeTempScenario("[particles]\ncount = 50\n");
    CHECK(errorOf(path, {"contact.friction_particle=\"95 deg\""}).find("(--set): contact.friction_particle") != std::string::npos);
    CHECK(errorOf(path, {"contact.friction_particle=20 deg"}).find("is not TOML") != std::string::npos);
    CHECK(errorOf(path, {"nokey"}).find("expected key=value") != std::string::npos);
    const ScenarioDef ok = loadScenario(path, {"contact.friction_particle=\"20 deg\"", "seed=9"});
    CHECK(ok.world.contact.friction_particle_deg == doctest::Approx(20.0));
    CHECK(ok.seed == 9);
    std::remove(path.c_str());
}

TEST_CASE("every shipped scenario file loads, and so does its copy as run")
{
    // All of them, so that a new check cannot leave one behind (the polygon scenarios once were).
    // `run` reads the scenario back from its run folder's copy, which has no base file: a key the
    // base gave that does not apply must not be in it (the polygon scenarios once failed there).
    int files = 0;
    for (const auto& e : std::filesystem::recursive_directory_iterator(std::string(OREHOLD_SOURCE_DIR) + "/scenarios")) {
        if (e.path().extension() != ".toml") continue;
        INFO(e.path().string());
        std::string resolved;
        CHECK_NOTHROW(loadScenario(e.path().string(), {}, &resolved));
        const std::string copy = writeTempScenario(resolved);
        CHECK_NOTHROW(loadScenario(copy, {}));
        std::remove(copy.c_str());
        ++files;
    }
    CHECK(files >= 20);
}

TEST_CASE("a key inherited from a base that does not apply here is ignored; written here, it is refused")
{
    // The base caps rotation (rolling_limit goes with the paper's rolling); the derived file turns
    // rolling off, as the polygon scenarios do.
    const std::string base = writeTempScenario("[particles]\ncount = 50\n[contact]\nrolling = \"paper_reduced\"\nrolling_limit = 2.5\n");
    const std::string name = std::filesystem::path(base).filename().string();
    const std::string derived = writeTempScenario("base = \"" + name + "\"\n[contact]\nrolling = \"none\"\n");
    std::string resolved;
    CHECK_NOTHROW(loadScenario(derived, {}, &resolved));
    CHECK(resolved.find("rolling_limit") == std::string::npos);  // the copy as run leaves it out
    const std::string own = writeTempScenario("base = \"" + name + "\"\n[contact]\nrolling = \"none\"\nrolling_limit = 1.0\n");
    CHECK(errorOf(own).rfind(own + ":4: contact.rolling_limit: valid only with", 0) == 0);
    CHECK_THROWS_WITH_AS(loadScenario(derived, {"contact.rolling_limit=1.0"}), doctest::Contains("valid only with"), InputError);
    // A --set of the choice passes over the file's own key too (a command line cannot delete
    // it), and the copy as run leaves it out; a --set of the key itself is still refused.
    CHECK_NOTHROW(loadScenario(base, {"contact.rolling=\"none\""}, &resolved));
    CHECK(resolved.find("rolling_limit") == std::string::npos);
    CHECK_THROWS_WITH_AS(loadScenario(base, {"contact.rolling=\"none\"", "contact.rolling_limit=1.0"}),
                         doctest::Contains("valid only with"), InputError);
    for (const std::string& f : {base, derived, own}) std::remove(f.c_str());
}

TEST_CASE("a bad key in a base file is named at its line in that file")
{
    const std::string base = writeTempScenario("[particles]\ncount = 50\n[contact]\nrolling_limit = -1\n");
    const std::string derived = writeTempScenario("base = \"" + std::filesystem::path(base).filename().string() + "\"\ntitle = \"d\"\n");
    const std::string msg = errorOf(derived);
    CHECK(msg.rfind(base + ":4: contact.rolling_limit", 0) == 0);
    std::remove(base.c_str());
    std::remove(derived.c_str());
}
