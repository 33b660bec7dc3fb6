#pragma once
// Wall-pressure sensors. Each wall is cut into bins along its length; every observed step each
// particle-wall contact adds its force on the wall to the bin holding its contact point. Sums run
// over an averaging window; pressure = mean force / (bin length x thickness). Sensors only read.
#include <iosfwd>
#include <string>
#include <vector>

#include "world.h"

namespace oh {

struct WallSensorDef {
    int bins = 20;              ///< bins per wall, used when bin_length_m == 0
    double bin_length_m = 0;    ///< > 0: bins of this length instead (the last one may be shorter)
    double thickness_m = 1.0;   ///< out-of-plane depth the force is spread over
};

struct WallProfile {
    std::vector<double> centre_m;        ///< bin centre, distance from the wall's first point
    std::vector<double> normal_pa;       ///< mean normal pressure (particles pushing on it)
    std::vector<double> shear_pa;        ///< mean shear, positive along p0 -> p1
    std::vector<double> contacts;        ///< mean contacts in the bin per step
    double normal_force_n = 0;           ///< wall total, per metre of thickness (N)
    double shear_force_n = 0;
    Vec2 force_n = Vec2::Zero();         ///< total force on the wall, x and y
    double window_s = 0;                 ///< averaging window actually covered
};

/// The bins wall sensors cut a wall of this length into.
int wallBinCount(double length_m, const WallSensorDef& def);

class WallSensors {
public:
    WallSensors(const World& world, const WallSensorDef& def);
    /// The same for walls at their reference place (contacts read back from another code).
    WallSensors(const std::vector<WallDef>& walls, const WallSensorDef& def);

    /// Starts a new averaging window (clears the sums).
    void reset(double t_s);
    /// Adds the world's current wall contacts (one observed step).
    void observe(const World& world);
    /// One observed step more, whose contacts come through add().
    void countStep() { ++steps_; }
    /// Adds one contact on wall w (now between a and b): the force of the particle on the wall (N
    /// per metre), at `point`, from a particle centred at `centre` (which side pushes).
    void add(int w, const Vec2& a, const Vec2& b, const Vec2& centre, const Vec2& point, const Vec2& force);
    /// Means over the window so far, for wall w.
    WallProfile profile(int w, double t_s) const;
    size_t wallCount() const { return bins_.size(); }
    /// Steps observed since the last reset.
    long steps() const { return steps_; }

    /// The running sums, for checkpoints (binary, this machine's layout).
    void save(std::ostream& out) const;
    void load(std::istream& in, const std::string& source);

private:
    struct Bins {
        double length_m = 0, bin_m = 0;
        std::vector<double> fn, ft, count;
        Vec2 force = Vec2::Zero();
        double fn_total = 0, ft_total = 0;
    };
    WallSensorDef def_;
    std::vector<Bins> bins_;
    double t0_ = 0;
    long steps_ = 0;
};

} // namespace oh
