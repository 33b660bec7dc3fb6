// Tilting the hold: turning the walls by +theta under fixed gravity and turning gravity by
// -theta in the hold's frame must be the same load. Checked on the floor's direction.
#include <doctest/doctest.h>

#include <cmath>

#include "run/tilt_schedule.h"
#include "walls.h"

using namespace oh;

TEST_CASE("a tilt by walls and a tilt by gravity load the floor alike (angle and sense)")
{
    const Vec2 g0(0.0, -9.81);
    for (double deg : {5.0, 10.0, 15.0, -12.0}) {
        CAPTURE(deg);
        const double theta = deg * M_PI / 180.0;
        WallDef floor{"bottom", Vec2(-0.2, 0.0), Vec2(0.2, 0.0), {}};
        floor.motion.schedule_time_s = {0.0, 1.0};
        floor.motion.schedule_angle_rad = {0.0, theta};
        const WallState tilted = wallStateAt(floor, 2.0);
        const Vec2 along_tilted = (tilted.b - tilted.a).normalized();
        // The same components of gravity along and across the floor, in each description.
        const Vec2 g = gravityInTiltedHold(g0, theta);
        CHECK(g.norm() == doctest::Approx(9.81).epsilon(1e-14));
        CHECK(g.x() == doctest::Approx(g0.dot(along_tilted)).epsilon(1e-12));
        CHECK(g.y() == doctest::Approx(g0.dot(perp(along_tilted))).epsilon(1e-12));
        // A positive tilt turns the floor counter-clockwise: the load slides towards -x, where
        // the floor is now lower (its left end went down).
        CHECK((tilted.a.y() < 0.0) == (theta > 0.0));
        CHECK((g.x() < 0.0) == (theta > 0.0));
    }
}
