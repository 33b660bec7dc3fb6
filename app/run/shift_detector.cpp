#include "run/shift_detector.h"

#include <algorithm>
#include <fmt/format.h>
#include <istream>
#include <ostream>

#include "errors.h"

namespace oh {

Vec2 ContainerPose::toReference(const Vec2& x) const
{
    const double c = std::cos(angle_rad), s = std::sin(angle_rad);
    const Vec2 d = x - pivot_now;
    return pivot_ref + Vec2(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
}

double movedMass(const std::vector<Vec2>& ref, const std::vector<Vec2>& pos, const std::vector<double>& mass,
                 const ContainerPose& pose, double limit_m)
{
    double moved = 0;
    for (size_t i = 0; i < ref.size(); ++i)
        if ((pose.toReference(pos[i]) - ref[i]).norm() > limit_m) moved += mass[i];
    return moved;
}

bool SustainedOnset::add(double t, double value, double angle_deg, double threshold, double sustain_s)
{
    if (found()) return false;
    if (value < threshold) {
        since_s = since_deg = NAN;
        return false;
    }
    if (std::isnan(since_s)) since_s = t, since_deg = angle_deg;
    // A relative margin: samples land on multiples of sample_every only up to rounding.
    if (t - since_s < sustain_s * (1 - 1e-9)) return false;
    onset_s = since_s, onset_deg = since_deg;
    return true;
}

void ShiftDetector::start(double t, const std::vector<Vec2>& pos, const std::vector<double>& radius,
                          const std::vector<double>& mass, const ContainerPose& pose)
{
    ref_.clear();
    for (const Vec2& x : pos) ref_.push_back(pose.toReference(x));
    std::vector<double> d(radius);
    std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
    s_ = State{};
    s_.started = 1;
    s_.next_sample_s = t;
    s_.limit_m = d.empty() ? 0.0 : c_.displacement_d * 2.0 * d[d.size() / 2];
    for (double m : mass) s_.total_mass += m;
}

void ShiftDetector::remove(const std::vector<uint8_t>& gone, const std::vector<double>& mass)
{
    size_t kept = 0;
    for (size_t i = 0; i < ref_.size(); ++i) {
        if (gone[i]) s_.removed_mass += mass[i];
        else ref_[kept++] = ref_[i];
    }
    ref_.resize(kept);
}

bool ShiftDetector::sample(double t, double angle_deg, const std::vector<Vec2>& pos, const std::vector<double>& mass,
                           const ContainerPose& pose)
{
    s_.next_sample_s += c_.sample_every_s;
    if (pos.size() != ref_.size())
        throw SimulationError(fmt::format("shift detector: {} particles now, {} when the tilt began", pos.size(), ref_.size()));
    s_.fraction = s_.total_mass > 0 ? (movedMass(ref_, pos, mass, pose, s_.limit_m) + s_.removed_mass) / s_.total_mass : 0.0;
    return s_.onset.add(t, s_.fraction, angle_deg, c_.mass_fraction, c_.sustain_s);
}

void ShiftDetector::save(std::ostream& out) const
{
    out.write(reinterpret_cast<const char*>(&s_), sizeof s_);
    const uint64_t n = ref_.size();
    out.write(reinterpret_cast<const char*>(&n), sizeof n);
    out.write(reinterpret_cast<const char*>(ref_.data()), std::streamsize(n * sizeof(Vec2)));
}

void ShiftDetector::load(std::istream& in, const std::string& source, size_t bytes_left, size_t particles)
{
    uint64_t n = 0;
    if (!in.read(reinterpret_cast<char*>(&s_), sizeof s_) || !in.read(reinterpret_cast<char*>(&n), sizeof n) ||
        n > bytes_left / sizeof(Vec2))
        throw InputError(fmt::format("{}: checkpoint data ends early (shift detector)", source));
    if (n != (s_.started != 0 ? particles : 0))
        throw InputError(fmt::format("{}: shift detector: {} reference positions for {} particles ({})", source, n, particles,
                                     s_.started != 0 ? "started" : "not started"));
    ref_.resize(n);
    if (!in.read(reinterpret_cast<char*>(ref_.data()), std::streamsize(n * sizeof(Vec2))))
        throw InputError(fmt::format("{}: checkpoint data ends early (shift detector)", source));
}

} // namespace oh
