#pragma once
// Particle state as plain arrays (structure of arrays), double precision, SI units per metre of
// thickness: a disc is a cylinder 1 m long, so mass is kg/m and inertia kg m^2/m.
#include <cstdint>
#include <vector>

#include "vec2.h"

namespace oh {

struct Particles {
    std::vector<Vec2> pos;       ///< centre of mass, m
    std::vector<Vec2> vel;       ///< m/s
    std::vector<Vec2> force;     ///< N/m, summed over the last step's contacts and gravity
    std::vector<double> angle;   ///< rad
    std::vector<double> omega;   ///< rad/s
    std::vector<double> torque;  ///< N m/m that drove the last step (after the rotation cap)
    std::vector<double> radius;  ///< m
    std::vector<double> mass;    ///< kg/m
    std::vector<double> inertia; ///< kg m^2/m about the centre
    std::vector<double> m_lim;   ///< N m/m: the paper's rotation cap alpha m g r (0 when unused)
    std::vector<uint8_t> locked; ///< 1 when the cap held the particle still in the last step
    std::vector<uint16_t> contact_count; ///< touching contacts in the last step

    size_t size() const { return pos.size(); }

    /// Appends a disc at rest. density in kg/m^3.
    void addDisc(const Vec2& centre, double radius_m, double density_kg_m3);
};

} // namespace oh
