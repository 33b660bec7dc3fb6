// The runner's side of the shift detector: the container's pose from the tilt schedules or the
// ship motion, the detector's reference at the start of the tilt or the motion, its samples, and
// its results.
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "motion/motion_frames.h"
#include "run/runner.h"

namespace oh {

ContainerPose Runner::containerPose(double t) const
{
    // Tilt by walls turns the container about the schedule's pivot; a motion in the inertial frame
    // turns it about the moving centre (as World's walls, walls.cpp); tilt by gravity and the hold
    // frame leave it be. A scenario has tilts or a motion, never both.
    ContainerPose pose;
    if (sc_.motion.active) {
        pose.pivot_ref = pose.pivot_now = sc_.motion.centre_m;
        if (sc_.motion.frame == MotionFrame::inertial) {
            const RigidPose r = inertialPose(motion_, clock_.t0_s, t);
            pose.pivot_now += r.offset_m;
            pose.angle_rad = r.angle_rad;
        }
        return pose;
    }
    pose.pivot_ref = pose.pivot_now = wall_tilt_.pivot;
    pose.angle_rad = wall_tilt_.angleAt(t);
    return pose;
}

double Runner::containerAngleDeg(double t) const
{
    const double roll = sc_.motion.active && !std::isnan(clock_.t0_s) ? motion_.at(t - clock_.t0_s).roll_rad : 0.0;
    return (wall_tilt_.angleAt(t) + gravity_tilt_.angleAt(t) + roll) * 180.0 / M_PI;
}

void Runner::sampleShift()
{
    if (clock_.phase == Phase::fill) return; // the tilt schedules exist from the end of filling
    const double t = world_->time(), half = 0.5 * world_->timeStep();
    const Particles& p = world_->particles();
    if (!shift_.started()) {
        double start = sc_.motion.active ? clock_.t0_s : INFINITY;  // the motion starts at t0
        for (const TiltSchedule* s : {&wall_tilt_, &gravity_tilt_})
            if (!s->time_s.empty()) start = std::min(start, s->time_s.front());
        if (t < start - half) return;
        shift_.start(t, p.pos, p.radius, p.mass, containerPose(t));
    }
    if (!shift_.due(t, half)) return;
    if (shift_.sample(t, containerAngleDeg(t), p.pos, p.mass, containerPose(t)) && sc_.shift.end_run) {
        // The IMSBC test stops tilting at the onset: nothing after it is part of the result.
        clock_.phase_start_s = t;
        startMeasure();
        clock_.phase = Phase::done;
    }
}

nlohmann::json Runner::shiftResults() const
{
    const SustainedOnset& o = shift_.onset();
    const ShiftCriterion& c = shift_.criterion();
    const auto orNull = [](double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v); };
    const std::string criterion = fmt::format(
        "mass fraction of particles displaced more than {:g} median diameters ({:g} mm) relative to the container since "
        "the {} began >= {:g}, at every sample (every {:g} s) for {:g} s; the onset is the first of those samples",
        c.displacement_d, shift_.limitM() * 1e3, sc_.motion.active ? "motion" : "tilt", c.mass_fraction, c.sample_every_s, c.sustain_s);
    if (!opt_.quiet) {
        if (o.found()) fmt::print("shift onset: container at {:.2f} deg, t = {:.3f} s ({})\n", o.onset_deg, o.onset_s, criterion);
        else fmt::print("shift onset: none (moved mass fraction at the end {:.4f}; {})\n", shift_.movedFraction(), criterion);
    }
    return {{"shift_onset_deg", orNull(o.onset_deg)}, {"shift_onset_s", orNull(o.onset_s)},
            {"shift_moved_fraction", shift_.movedFraction()}, {"shift_displacement_limit_m", shift_.limitM()},
            {"shift_criterion", criterion}};
}

} // namespace oh
