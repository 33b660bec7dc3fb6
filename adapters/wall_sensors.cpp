#include "wall_sensors.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include <istream>
#include <ostream>

#include "errors.h"

namespace oh {

int wallBinCount(double length_m, const WallSensorDef& def)
{
    return def.bin_length_m > 0 ? std::max(1, int(std::ceil(length_m / def.bin_length_m - 1e-9))) : def.bins;
}

WallSensors::WallSensors(const World& world, const WallSensorDef& def) : WallSensors(world.walls(), def) {}

WallSensors::WallSensors(const std::vector<WallDef>& walls, const WallSensorDef& def) : def_(def)
{
    if (def.bins < 1 || def.bins > 100000)
        throw InputError(fmt::format("sensors.bins = {}: out of range (allowed: 1 to 100000)", def.bins));
    if (!(def.bin_length_m >= 0.0))
        throw InputError(fmt::format("sensors.bin_length = {} m: must be >= 0", def.bin_length_m));
    if (!(def.thickness_m > 0.0))
        throw InputError(fmt::format("sensors.thickness = {} m: must be > 0", def.thickness_m));
    for (const WallDef& w : walls) {
        Bins b;
        b.length_m = (w.p1 - w.p0).norm();
        const int n = wallBinCount(b.length_m, def);
        b.bin_m = def.bin_length_m > 0 ? def.bin_length_m : b.length_m / n;
        b.fn.assign(n, 0.0);
        b.ft.assign(n, 0.0);
        b.count.assign(n, 0.0);
        bins_.push_back(b);
    }
}

void WallSensors::reset(double t_s)
{
    for (Bins& b : bins_) {
        std::fill(b.fn.begin(), b.fn.end(), 0.0);
        std::fill(b.ft.begin(), b.ft.end(), 0.0);
        std::fill(b.count.begin(), b.count.end(), 0.0);
        b.force.setZero();
        b.fn_total = b.ft_total = 0.0;
    }
    t0_ = t_s;
    steps_ = 0;
}

void WallSensors::observe(const World& world)
{
    ++steps_;
    for (const WallContact& c : world.contacts().wall) {
        if (!c.touching) continue;
        const WallState& w = world.wallStates()[c.j];
        // Force of the particle on the wall: minus the contact force on the particle.
        add(c.j, w.a, w.b, world.particles().pos[c.i], c.point, -(c.f_n * c.normal + c.f_t * perp(c.normal)));
    }
}

void WallSensors::add(int w, const Vec2& a, const Vec2& b_end, const Vec2& centre, const Vec2& point, const Vec2& f)
{
    Bins& b = bins_[w];
    const Vec2 along = (b_end - a) / b.length_m;
    Vec2 side = perp(along);
    if (side.dot(centre - a) < 0) side = -side;
    const double fn = -f.dot(side), ft = f.dot(along);
    const double s = (point - a).dot(along);
    const int k = std::clamp(int(s / b.bin_m), 0, int(b.fn.size()) - 1);
    b.fn[k] += fn;
    b.ft[k] += ft;
    b.count[k] += 1.0;
    b.force += f;
    b.fn_total += fn;
    b.ft_total += ft;
}

WallProfile WallSensors::profile(int w, double t_s) const
{
    const Bins& b = bins_[w];
    const double inv = steps_ > 0 ? 1.0 / steps_ : 0.0;
    WallProfile p;
    for (size_t k = 0; k < b.fn.size(); ++k) {
        const double start = k * b.bin_m;
        const double len = std::min(b.bin_m, b.length_m - start);
        const double area = len * def_.thickness_m;
        p.centre_m.push_back(start + 0.5 * len);
        p.normal_pa.push_back(b.fn[k] * inv / area);
        p.shear_pa.push_back(b.ft[k] * inv / area);
        p.contacts.push_back(b.count[k] * inv);
    }
    p.normal_force_n = b.fn_total * inv;
    p.shear_force_n = b.ft_total * inv;
    p.force_n = b.force * inv;
    p.window_s = t_s - t0_;
    return p;
}

void WallSensors::save(std::ostream& out) const
{
    auto put = [&](const auto& v) { out.write(reinterpret_cast<const char*>(&v), sizeof v); };
    put(t0_), put(steps_), put(uint64_t(bins_.size()));
    for (const Bins& b : bins_) {
        put(uint64_t(b.fn.size()));
        for (size_t k = 0; k < b.fn.size(); ++k) put(b.fn[k]), put(b.ft[k]), put(b.count[k]);
        put(b.force), put(b.fn_total), put(b.ft_total);
    }
}

void WallSensors::load(std::istream& in, const std::string& source)
{
    auto get = [&](auto& v) {
        if (!in.read(reinterpret_cast<char*>(&v), sizeof v))
            throw InputError(fmt::format("{}: truncated sensor state", source));
    };
    uint64_t walls = 0;
    get(t0_), get(steps_), get(walls);
    if (walls != bins_.size()) throw InputError(fmt::format("{}: sensor state for {} walls, scenario has {}", source, walls, bins_.size()));
    for (Bins& b : bins_) {
        uint64_t n = 0;
        get(n);
        if (n != b.fn.size()) throw InputError(fmt::format("{}: sensor bins do not match the scenario", source));
        for (size_t k = 0; k < n; ++k) get(b.fn[k]), get(b.ft[k]), get(b.count[k]);
        get(b.force), get(b.fn_total), get(b.ft_total);
    }
}

} // namespace oh
