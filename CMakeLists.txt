cmake_minimum_required(VERSION 3.18)
project(orehold VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(OREHOLD_BUILD_TESTS "Build the doctest suite" ${PROJECT_IS_TOP_LEVEL})
option(OREHOLD_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)

find_package(box2d REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)

# Same scenario + same seed -> same numbers: no fused multiply-add reordering between builds.
add_compile_options(-Wall -Wextra -ffp-contract=off)
if(OREHOLD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# The DEM library: the only code that includes Box2D.
add_library(orehold_core STATIC
  adapters/box2d_broadphase.cpp
  adapters/contact_law/registry.cpp
  adapters/contact_law/restitution.cpp
  adapters/contact_list.cpp
  adapters/packing.cpp
  adapters/particles.cpp
  adapters/time_step.cpp
  adapters/wall_sensors.cpp
  adapters/walls.cpp
  adapters/world.cpp
)
target_include_directories(orehold_core PUBLIC adapters)
target_link_libraries(orehold_core PUBLIC box2d::box2d Eigen3::Eigen fmt::fmt)

add_executable(orehold app/main.cpp)
target_link_libraries(orehold PRIVATE orehold_core)

add_executable(orehold_bench tools/bench_settled_box.cpp)
target_link_libraries(orehold_bench PRIVATE orehold_core)

if(OREHOLD_BUILD_TESTS)
  enable_testing()
  find_package(doctest REQUIRED)
  add_executable(orehold_tests
    tests/main.cpp
    tests/test_contact_law.cpp
    tests/test_two_discs.cpp
    tests/test_disc_on_wall.cpp
    tests/test_rolling.cpp
    tests/test_box.cpp
  )
  target_link_libraries(orehold_tests PRIVATE orehold_core doctest::doctest)
  include(${doctest_DIR}/doctest.cmake)
  doctest_discover_tests(orehold_tests)
endif()
