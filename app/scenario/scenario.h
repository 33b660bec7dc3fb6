#pragma once
// A scenario: what a .toml file describes, with the paper's defaults filled in. loadScenario()
// reads and validates it; buildWorld() turns it into a World. The procedure (fill, settle, events,
// measure) is carried out by the runner (app/run/).
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "motion/motion_def.h"
#include "packing.h"
#include "rules/dry_bulk.h"
#include "scenario/choices.h"
#include "run/shift_detector.h"
#include "scenario/hold_section.h"
#include "scenario/expectations.h"
#include "scenario/pour_def.h"
#include "wall_sensors.h"
#include "world.h"

namespace oh {

struct ContainerDef {
    ContainerType type = ContainerType::box;
    double width_m = 0.4;         ///< box: the paper's 400 x 450 mm
    double height_m = 0.45;
    bool top = false;
    std::vector<WallDef> segments; ///< type = segments, or the plates of type = hold
    HoldDimensions hold;           ///< type = hold from dimensions
    bool hold_from_points = false; ///< type = hold given as a list of points
    std::vector<Vec2> outline;     ///< type = hold: the section's outline (closed by its top)
    /// Particles whose centre falls below this height are taken out (discharge); -inf: never.
    double sink_below_m = -INFINITY;
    uint8_t wall_material = kDefaultWallMaterial;  ///< wall_material: every wall's, unless ...
    std::map<std::string, uint8_t> wall_materials; ///< ... [container.wall_materials] names the wall
};

/// [[particles.family]]: a share of the particle count with its own material and radii.
struct FamilyDef {
    uint8_t material = kDefaultParticleMaterial;
    double fraction = 1.0;          ///< of the particle count
    SizeDistributionDef sizes;      ///< the family's radii (default: those of [particles])
};

struct FillDef {
    FillMethod method = FillMethod::lattice;
    int count = 0;                  ///< particles; 0 means: from fill_height
    double fill_height_m = 0;       ///< target settled height, used when count == 0
    int layers = 4;                 ///< method = layers
    double fill_top_m = 0;          ///< top of the region the lattice is laid out in (0: automatic)
    double packing_fraction = 0.82; ///< settled 2D packing, to turn fill_height into a count
    std::vector<Vec2> region;       ///< fill_region: the lattice only inside this polygon (empty: the container)
};

struct ShapeDef {
    ShapeKind shape = ShapeKind::disc;
    PolygonKind polygon = PolygonKind::regular;
    int sides = 6;                  ///< regular: sides; irregular: points the hull is taken of (3-8)
    double elongation = 1.0;        ///< irregular: aspect ratio of the ellipse the points lie on
    double angularity = 0.2;        ///< irregular: radial jitter of the points, 0..0.9
    double polygon_fraction = 1.0;  ///< share of the particles that are polygons (the rest discs)
    Body body = Body::disc;
};

/// [[procedure.events]], one struct per type (EventDef::what).
struct RemoveWallEvent {
    std::string wall;
};
struct TiltEvent {
    double angle_rad = 0;              ///< final angle, counter-clockwise positive
    double duration_s = 5;             ///< ramp time (the paper: about 5 s)
    TiltMethod method = TiltMethod::walls;
    std::optional<Vec2> pivot;         ///< by walls: the pivot (absent: the container's bottom centre)
};
struct TrimEvent {
    double level_m = 0;                ///< particles whose centre lies above this height are taken out
};
struct EventDef {
    double at_s = 0;                   ///< after the end of settling
    std::variant<RemoveWallEvent, TiltEvent, TrimEvent> what;
    const RemoveWallEvent* removal() const { return std::get_if<RemoveWallEvent>(&what); }
    const TiltEvent* tilt() const { return std::get_if<TiltEvent>(&what); }
    const TrimEvent* trim() const { return std::get_if<TrimEvent>(&what); }
    double endS() const { return at_s + (tilt() ? tilt()->duration_s : 0.0); }  ///< a tilt lasts its ramp
};

/// The TOML name of an event's type (in the variant's order).
inline const char* eventTypeName(const EventDef& e) { return std::array{"remove_wall", "tilt", "trim"}[e.what.index()]; }

/// The file a run with output.fill_state = true writes into its folder (procedure.start_from).
inline constexpr const char* kFillStateFile = "fill_state.bin";

struct ProcedureDef {
    double settle_energy_j_m = 1e-9; ///< settled when kinetic energy per particle is below this
    double settle_check_s = 0.01;    ///< how often the criterion is checked (simulated time)
    double settle_min_s = 0.1;
    double settle_max_s = 5.0;       ///< a settle phase that has not met the criterion by then ends anyway (reported)
    std::vector<EventDef> events;
    double run_after_s = 0.5;        ///< after the last event ends
    ProcedureEnd end = ProcedureEnd::time;
    /// A fill_state.bin (or the run folder that holds one), absolute: the run begins where that
    /// fill ended instead of filling (run/fill_state.h); empty: fill as usual.
    std::string start_from;
};

struct SensorsDef {
    WallSensorDef walls;
    double window_s = 0.2;           ///< averaging window at the end of the run
};

struct OutputDef {
    double series_every_s = 0.01;    ///< time series sampling
    double frame_every_s = 0;        ///< ParaView + picture frames; 0: only the final state
    bool vtk = true;
    bool pictures = true;
    std::string color_by = "speed";
    double checkpoint_every_s = 0;   ///< simulated seconds between checkpoints; 0: only on a signal
    int progress_every_s = 5;        ///< wall seconds between plain progress lines (not a tty)
    double surface_bin_m = 0;        ///< surface profile bin width; 0: two largest diameters
    bool energy = false;             ///< keep the energy balance (WorldDef::energy_balance); it costs about a third of the speed
    double max_disk_bytes = 2e9;     ///< frames and series estimated above this are refused up front (run/limits.h)
    bool fill_state = false;         ///< write fill_state.bin when the fill has settled, for procedure.start_from
};

/// [rules]: the class rules' dry-bulk pressure written beside the DEM's (app/rules/dry_bulk.h).
struct RulesDef {
    double repose_angle_rad = kRuleReposeAngleDeg * M_PI / 180.0; ///< psi
};

/// [shift]: the onset of bulk sliding under a tilt (run/shift_detector.h).
struct ShiftDef {
    bool detect = false;
    ShiftCriterion criterion;
    bool end_run = false;           ///< end the run at the onset, as the IMSBC test stops tilting
};

struct ScenarioDef {
    std::string file;
    std::string title;
    uint64_t seed = 1;
    WorldDef world;
    SizeDistributionDef sizes;      ///< with families: their mixture, which the lattice draws from
    std::vector<FamilyDef> families;///< empty: every particle of the default material
    ShapeDef shapes;
    FillDef fill;
    PourDef pour;                   ///< fill.method = pour
    ContainerDef container;
    ProcedureDef procedure;
    SensorsDef sensors;
    OutputDef output;
    RulesDef rules;
    ShiftDef shift;
    std::vector<ExpectDef> expect;  ///< [[expect]]: checked at the end of the run
    MotionDef motion;               ///< [motion]: the hold rolls, sways, heaves (active when given)
};

/// Reads a scenario; `overrides` are "key=value" strings (--set), value in TOML syntax.
/// Throws InputError naming file, line, key and allowed range. `resolved_toml`, when given,
/// receives the scenario as read (base files merged, overrides applied), to rerun it alone.
ScenarioDef loadScenario(const std::string& path, const std::vector<std::string>& overrides,
                         std::string* resolved_toml = nullptr);

/// The container's walls as the World gets them (box side walls reach fill_top).
std::vector<WallDef> containerWalls(const ScenarioDef& s);
/// Middle of the container's extent in x, at its lowest point (default pivot and roll centre).
Vec2 containerBottomCentre(const ScenarioDef& s);
/// All particles of the scenario at their lattice places (layers are cut from them by the runner).
Particles scenarioParticles(const ScenarioDef& s);
/// For fill = pour: the smallest and the largest disc the size distribution draws (the time step
/// is set by the lightest particle that will ever be poured), apart, below the container.
Particles pourSizeSample(const ScenarioDef& s);
/// Reads [pour] (after the particles and the container); valid only with fill = pour.
class Section;
void readPour(Section s, ScenarioDef& sc);
/// The mean of r^2 over the size distribution (m^2).
double meanSquaredRadius(const SizeDistributionDef& d);
/// The particle count the scenario asks for (from count or fill_height; a pour's expected count).
int scenarioParticleCount(const ScenarioDef& s);

/// The world's materials: the two defaults, then [materials.NAME] (material.h).
std::vector<NamedMaterial> scenarioMaterials(const ScenarioDef& s);
/// The contact law with every pair of the scenario's materials.
ContactLaw scenarioLaw(const ScenarioDef& s);

/// The scenario with every default filled in, for summary.json.
nlohmann::json scenarioJson(const ScenarioDef& s);

} // namespace oh
