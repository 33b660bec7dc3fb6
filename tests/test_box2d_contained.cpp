// Box2D stays inside adapters/*.cpp (issue 8): every adapters header (app/ and tests/ include
// them; the list is made at configure time) is included here, and none may bring in a Box2D
// header, each of which defines its B2_*_H guard.
#include "all_adapter_headers.h"

#include <doctest/doctest.h>

#if defined(B2_API_H) || defined(B2_TYPES_H) || defined(B2_SETTINGS_H) || defined(B2_MATH_H) || defined(B2_COLLISION_H)
constexpr bool kBox2dSeen = true;
#else
constexpr bool kBox2dSeen = false;
#endif

TEST_CASE("no adapters header brings in a Box2D header")
{
    CHECK_FALSE(kBox2dSeen);
}
