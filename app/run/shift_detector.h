#pragma once
// The onset of bulk sliding (cargo shift) in a run whose container tilts or rolls slowly. Every
// `sample_every` the detector takes each particle's displacement relative to the container since
// the tilt began (the container's rigid motion removed) and the mass fraction of the particles
// that have moved more than `displacement` median diameters. The onset is the first sample from
// which that fraction stays at or above `mass_fraction` for `sustain`. Elastic creep of a packing
// moves particles by microns; a sliding layer carries them past half a diameter within a fraction
// of a second, so the signal steps from near zero to the sliding layer's share. A particle taken
// out of the run (over the rim, into a sink) counts as moved.
#include <cmath>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "vec2.h"

namespace oh {

struct ShiftCriterion {
    double displacement_d = 0.5;  ///< moved: displacement above this many median diameters
    double mass_fraction = 0.1;   ///< onset: moved mass fraction at or above this
    double sustain_s = 0.2;       ///< ... at every sample for this long
    double sample_every_s = 0.005;
};

/// The container's rigid motion: the point at x in its reference configuration is now at
/// pivot_now + R(angle_rad) (x - pivot_ref).
struct ContainerPose {
    Vec2 pivot_ref = Vec2::Zero(), pivot_now = Vec2::Zero();
    double angle_rad = 0;
    /// The reference-configuration point that is at x now.
    Vec2 toReference(const Vec2& x) const;
};

/// Mass of the particles whose position, taken back to the container's reference configuration,
/// lies more than limit_m from ref (reference positions, same order).
double movedMass(const std::vector<Vec2>& ref, const std::vector<Vec2>& pos, const std::vector<double>& mass,
                 const ContainerPose& pose, double limit_m);

/// A sampled signal that must stay at or above a threshold for a time. Plain data (checkpoints).
struct SustainedOnset {
    double since_s = NAN, since_deg = NAN; ///< first sample of the current run at or above the threshold
    double onset_s = NAN, onset_deg = NAN; ///< that sample, once the run has lasted sustain
    bool found() const { return !std::isnan(onset_s); }
    /// Adds the sample (t, value) taken at container angle angle_deg; true when it completes the onset.
    bool add(double t, double value, double angle_deg, double threshold, double sustain_s);
};

class ShiftDetector {
public:
    explicit ShiftDetector(ShiftCriterion c = {}) : c_(c) {}

    /// Takes the reference at time t: positions now (world frame), radii (the median diameter
    /// sets the displacement limit), masses and the container's pose now.
    void start(double t, const std::vector<Vec2>& pos, const std::vector<double>& radius, const std::vector<double>& mass,
               const ContainerPose& pose);
    bool started() const { return s_.started != 0; }
    /// Is a sample due at time t (within half a step)?
    bool due(double t, double half_step_s) const { return s_.started != 0 && t >= s_.next_sample_s - half_step_s; }
    /// The particles with gone[i] != 0 leave the run (a sink): they count as moved from now on.
    void remove(const std::vector<uint8_t>& gone, const std::vector<double>& mass);
    /// One sample; true when it completes the onset.
    bool sample(double t, double angle_deg, const std::vector<Vec2>& pos, const std::vector<double>& mass,
                const ContainerPose& pose);

    const SustainedOnset& onset() const { return s_.onset; }
    double movedFraction() const { return s_.fraction; }
    double limitM() const { return s_.limit_m; }
    const ShiftCriterion& criterion() const { return c_; }

    /// Bytes of the plain state save() writes before the positions (the checkpoint's layout stamp).
    static size_t stateBytes() { return sizeof(State); }
    void save(std::ostream& out) const;
    /// Reads what save() wrote for a world of `particles`; a bad count throws InputError naming
    /// `source`: once started, the reference holds a position per particle (remove() reads them).
    void load(std::istream& in, const std::string& source, size_t bytes_left, size_t particles);

private:
    struct State { // plain data, saved as bytes
        int64_t started = 0;
        double next_sample_s = 0, limit_m = 0, fraction = 0;
        double total_mass = 0, removed_mass = 0;  ///< at the start; taken out since
        SustainedOnset onset;
    };
    ShiftCriterion c_;
    State s_;
    std::vector<Vec2> ref_; ///< reference positions, container's reference configuration
};

} // namespace oh
