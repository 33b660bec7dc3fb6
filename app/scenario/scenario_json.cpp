// The scenario echoed with every default filled in (summary.json), in SI units with the unit in
// each key name.
#include "scenario/scenario.h"

#include <algorithm>
#include <fmt/format.h>

#include "contact_law/contact_law.h"
#include "scenario/materials_report.h"
#include "scenario/read_motion.h"

namespace oh {
namespace {

nlohmann::json point(const Vec2& p) { return {p.x(), p.y()}; }

/// [contact] from its declaration: key_unit = value, null for an absent optional key.
nlohmann::json contactJson(const ContactLawDef& c)
{
    nlohmann::json j;
    for (const ContactChoice& ch : contactChoices()) j[ch.key] = c.*ch.value;
    for (const ContactParameter& p : contactParameters()) {
        std::string key = *p.unit ? fmt::format("{}_{}", p.key, p.unit) : p.key;
        std::replace(key.begin(), key.end(), '/', '_');  // impact_velocity_m_s
        if (p.value) j[key] = c.*p.value;
        else j[key] = c.*p.optional ? nlohmann::json(*(c.*p.optional)) : nlohmann::json(nullptr);
    }
    return j;
}

/// type = hold: its dimensions (SI, angles in deg) or its points; null for other containers.
nlohmann::json holdJson(const ContainerDef& c)
{
    if (c.type != ContainerType::hold) return nullptr;
    if (c.hold_from_points) {
        nlohmann::json pts = nlohmann::json::array();
        for (const Vec2& p : c.outline) pts.push_back(point(p));
        return {{"points_m", pts}};
    }
    const HoldDimensions& d = c.hold;
    return {{"breadth_m", d.breadth_m}, {"depth_m", d.depth_m}, {"double_bottom_m", d.double_bottom_m},
            {"hopper_breadth_m", d.hopper_breadth_m}, {"hopper_angle_deg", d.hopper_angle_rad * 180 / M_PI},
            {"topside_breadth_m", d.topside_breadth_m}, {"topside_angle_deg", d.topside_angle_rad * 180 / M_PI},
            {"hatch_width_m", d.hatch_width_m}, {"coaming_height_m", d.coaming_height_m}};
}

} // namespace

nlohmann::json scenarioJson(const ScenarioDef& s)
{
    using nlohmann::json;
    const ContactLawDef& c = s.world.contact;
    json walls = json::array();
    for (const WallDef& w : containerWalls(s)) walls.push_back({{"name", w.name}, {"from_m", point(w.p0)}, {"to_m", point(w.p1)}});
    json events = json::array();
    for (const EventDef& e : s.procedure.events) {
        json ev = {{"type", eventTypeName(e)}, {"at_s", e.at_s}};
        if (const RemoveWallEvent* r = e.removal()) ev["wall"] = r->wall;
        if (const TrimEvent* t = e.trim()) ev["level_m"] = t->level_m;
        if (const TiltEvent* t = e.tilt())
            ev.update({{"angle_deg", t->angle_rad * 180 / M_PI}, {"duration_s", t->duration_s},
                       {"method", nameOf(t->method)}, {"pivot_m", t->pivot ? point(*t->pivot) : json(nullptr)}});
        events.push_back(ev);
    }
    json region = json::array();
    for (const Vec2& q : s.fill.region) region.push_back(point(q));
    const PourDef& p = s.pour;
    const auto finite = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
    const json pour = {{"spout_m", point(p.spout)}, {"width_m", p.width_m}, {"traverse_to_m", finite(p.traverse_to_m)},
                       {"traverse_speed_m_s", p.traverse_speed_m_s}, {"flow_kg_m_s", p.flow_kg_m_s},
                       {"particle_rate_per_s", p.particle_rate_per_s}, {"mass_kg_m", finite(p.mass_kg_m)},
                       {"level_m", finite(p.level_m)}, {"speed_m_s", p.speed_m_s}, {"tries", p.tries}};
    return {
        {"file", s.file},
        {"title", s.title},
        {"seed", s.seed},
        {"gravity_m_s2", -s.world.gravity_m_s2.y()},
        {"material", {{"density_kg_m3", s.world.material.density_kg_m3},
                      {"youngs_modulus_pa", s.world.material.youngs_modulus_pa},
                      {"poisson_ratio", s.world.material.poisson_ratio},
                      {"wall_youngs_modulus_pa", std::isfinite(s.world.wall_material.youngs_modulus_pa)
                                                     ? json(s.world.wall_material.youngs_modulus_pa) : json("rigid")},
                      {"wall_poisson_ratio", s.world.wall_material.poisson_ratio}}},
        {"contact", contactJson(c)},
        {"particles", {{"shape", nameOf(s.shapes.shape)}, {"body", nameOf(s.shapes.body)}, {"polygon", nameOf(s.shapes.polygon)}, {"sides", s.shapes.sides},
                       {"elongation", s.shapes.elongation}, {"angularity", s.shapes.angularity},
                       {"polygon_fraction", s.shapes.polygon_fraction}, {"radius_min_m", s.sizes.r_min_m}, {"radius_max_m", s.sizes.r_max_m},
                       {"classes", s.sizes.classes}, {"radii_m", s.sizes.radii_m}, {"fractions", s.sizes.fractions},
                       {"count", scenarioParticleCount(s)}, {"fill_height_m", s.fill.fill_height_m}, {"fill_top_m", s.fill.fill_top_m},
                       {"fill", nameOf(s.fill.method)}, {"layers", s.fill.layers}, {"packing_fraction", s.fill.packing_fraction},
                       {"fill_region_m", region}}},
        {"pour", s.fill.method == FillMethod::pour ? pour : json(nullptr)},
        {"container", {{"type", nameOf(s.container.type)}, {"width_m", s.container.width_m}, {"height_m", s.container.height_m},
                       {"top", s.container.top}, {"walls", walls}, {"hold", holdJson(s.container)},
                       {"sink_below_m", std::isfinite(s.container.sink_below_m) ? json(s.container.sink_below_m) : json("none")}}},
        {"procedure", {{"settle_energy_j_m", s.procedure.settle_energy_j_m}, {"settle_check_s", s.procedure.settle_check_s},
                       {"settle_min_s", s.procedure.settle_min_s}, {"settle_max_s", s.procedure.settle_max_s},
                       {"events", events}, {"run_after_s", s.procedure.run_after_s}, {"end", nameOf(s.procedure.end)},
                       {"start_from", s.procedure.start_from}}},
        {"sensors", {{"bins", s.sensors.walls.bins}, {"bin_length_m", s.sensors.walls.bin_length_m},
                     {"thickness_m", s.sensors.walls.thickness_m}, {"window_s", s.sensors.window_s}}},
        {"output", {{"series_every_s", s.output.series_every_s}, {"frame_every_s", s.output.frame_every_s},
                    {"vtk", s.output.vtk}, {"pictures", s.output.pictures}, {"color_by", s.output.color_by},
                    {"checkpoint_every_s", s.output.checkpoint_every_s}, {"surface_bin_m", s.output.surface_bin_m},
                    {"progress_every_s", s.output.progress_every_s}, {"energy", s.output.energy},
                    {"max_disk_mb", s.output.max_disk_bytes / 1e6}, {"fill_state", s.output.fill_state}}},
        {"rules", {{"repose_angle_deg", s.rules.repose_angle_rad * 180 / M_PI}}},
        {"shift", {{"detect", s.shift.detect}, {"displacement_d", s.shift.criterion.displacement_d},
                   {"mass_fraction", s.shift.criterion.mass_fraction}, {"sustain_s", s.shift.criterion.sustain_s},
                   {"sample_every_s", s.shift.criterion.sample_every_s}, {"end_run", s.shift.end_run}}},
        {"expect", expectDefsJson(s.expect)},
        {"motion", motionJson(s.motion)},
        {"time_step", {{"safety", s.world.time_step_safety}, {"value_s", s.world.time_step_s},
                       {"max_overlap", s.world.max_overlap_fraction}}},
        {"materials", materialsJson(s)},
    };
}

} // namespace oh
