cmake_minimum_required(VERSION 3.21)  # PROJECT_IS_TOP_LEVEL
project(orehold VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(OREHOLD_BUILD_TESTS "Build the doctest suite" ${PROJECT_IS_TOP_LEVEL})
option(OREHOLD_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(OREHOLD_FUZZ "Build the libFuzzer targets in tests/fuzz/ (clang only; see tools/fuzz)" OFF)

find_package(box2d REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(OpenMP REQUIRED)

# Same scenario + same seed -> same numbers: no fused multiply-add reordering between builds.
# -fno-math-errno: sqrt inlines without its errno branch (its value is IEEE's either way).
add_compile_options(-Wall -Wextra -ffp-contract=off -fno-math-errno)
# Link-time optimisation in optimised builds without instrumentation: the contact stage's
# functions sit in several files (polygon pairs: world_contacts, polygon_contact, polygon_clip),
# and inlined across them the polygon beds ran 3 to 6 % faster (report/speed-log.md), bit for bit the same.
if(NOT OREHOLD_SANITIZE AND NOT OREHOLD_FUZZ AND CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo)$")
  include(CheckIPOSupported)
  check_ipo_supported(RESULT orehold_ipo OUTPUT orehold_ipo_why LANGUAGES CXX)
  if(orehold_ipo)
    set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ON)
  else()
    message(STATUS "No link-time optimisation: ${orehold_ipo_why}")
  endif()
endif()
# Profile-guided optimisation, in two builds of the same build directory (tools/setup): "generate"
# instruments the code, and its training runs (tools/pgo-train) write the profile to
# OREHOLD_PGO_DIR; "use" builds with that profile. The profile decides only layout, inlining and
# which branches come first: no floating-point result changes (-ffp-contract=off, no fast-math),
# so the numbers are bit for bit those of a build without it. Code the training never ran is
# optimised as without a profile (-fprofile-partial-training), not as cold.
set(OREHOLD_PGO "" CACHE STRING "Profile-guided optimisation: empty (none), generate or use")
set(OREHOLD_PGO_DIR "${CMAKE_BINARY_DIR}/pgo" CACHE PATH "Where the training runs write the profile")
if(OREHOLD_PGO STREQUAL "generate")
  add_compile_options(-fprofile-generate -fprofile-update=single "-fprofile-dir=${OREHOLD_PGO_DIR}")
  add_link_options(-fprofile-generate)
elseif(OREHOLD_PGO STREQUAL "use")
  # A source edited since the training gives a warning for its functions, not an error.
  # -fprofile-correction: a two-thread training run's counters race (-fprofile-update=single).
  add_compile_options(-fprofile-use -fprofile-partial-training -fprofile-correction "-fprofile-dir=${OREHOLD_PGO_DIR}" -Wno-missing-profile
                      -Wno-error=coverage-mismatch)
elseif(NOT OREHOLD_PGO STREQUAL "")
  message(FATAL_ERROR "OREHOLD_PGO is '${OREHOLD_PGO}': allowed are empty (none), generate and use")
endif()
if(OREHOLD_PGO AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  message(FATAL_ERROR "OREHOLD_PGO needs GCC (its -fprofile-* options); the compiler is ${CMAKE_CXX_COMPILER_ID}")
endif()
if(OREHOLD_SANITIZE)
  # Any report ends the process, so that the test that triggered it fails.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(OREHOLD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "OREHOLD_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
  endif()
  # Coverage for libFuzzer in every library; only the fuzz targets link its main().
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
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
  adapters/polygon_clip.cpp
  adapters/polygon_contact.cpp
  adapters/polygon_shape.cpp
  adapters/time_step.cpp
  adapters/wall_sensors.cpp
  adapters/walls.cpp
  adapters/world.cpp
  adapters/world_contacts.cpp
  adapters/world_energy.cpp
  adapters/world_state.cpp
  adapters/world_reorder.cpp
  adapters/space_filling_curve.cpp
)
target_include_directories(orehold_core PUBLIC adapters)
set_source_files_properties(adapters/box2d_broadphase.cpp PROPERTIES COMPILE_DEFINITIONS OREHOLD_BOX2D_VERSION="${box2d_VERSION}")
target_link_libraries(orehold_core PUBLIC box2d::box2d Eigen3::Eigen fmt::fmt OpenMP::OpenMP_CXX)

include(app/output/outputs.cmake)

find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)

# The application layer: scenario files, the procedure runner, the subcommands. No physics.
add_library(orehold_app STATIC
  app/build/build_info.cpp
  app/commands.cpp
  app/export/export_lammps.cpp
  app/export/import_lammps.cpp
  app/export/import_run_folder.cpp
  app/export/lammps_dump.cpp
  app/export/lammps_deck.cpp
  app/export/lammps_mapping.cpp
  app/motion/design_roll.cpp
  app/motion/motion_csv.cpp
  app/motion/motion_frames.cpp
  app/motion/ship_motion.cpp
  app/run/cargo_shape.cpp
  app/run/checkpoint_file.cpp
  app/run/derived.cpp
  app/run/energy_report.cpp
  app/run/forecast.cpp
  app/run/janssen.cpp
  app/run/limits.cpp
  app/run/pour.cpp
  app/run/pressure_history.cpp
  app/run/progress.cpp
  app/run/rule_compare.cpp
  app/run/wall_results.cpp
  app/run/run_checkpoint.cpp
  app/run/run_clock_check.cpp
  app/run/fill_state.cpp
  app/run/run_fill_state.cpp
  app/run/run_figures.cpp
  app/run/run_outputs.cpp
  app/run/runner.cpp
  app/run/settle_record.cpp
  app/run/run_history.cpp
  app/run/run_shift.cpp
  app/run/shift_detector.cpp
  app/run/take_out.cpp
  app/run/tilt_schedule.cpp
  app/rules/dry_bulk.cpp
  app/scenario/expectations.cpp
  app/scenario/hold_section.cpp
  app/scenario/scenario.cpp
  app/serve/file_server.cpp
  app/scenario/scenario_build.cpp
  app/scenario/key_table.cpp
  app/scenario/materials_report.cpp
  app/scenario/read_materials.cpp
  app/scenario/read_motion.cpp
  app/scenario/scenario_json.cpp
  app/scenario/scenario_pour.cpp
  app/scenario/toml_reader.cpp
  app/scenario/units.cpp
  app/sweep/sweep_command.cpp
  app/sweep/sweep_jobs.cpp
  app/sweep/sweep_plan.cpp
  app/sweep/sweep_forecast.cpp
  app/sweep/sweep_table.cpp
)
target_include_directories(orehold_app PUBLIC app)
# The build's identity (app/build/build_info.h): the commit at every build, the rest at configure time.
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type_upper)
get_directory_property(orehold_options COMPILE_OPTIONS)
if(CMAKE_INTERPROCEDURAL_OPTIMIZATION)
  list(APPEND orehold_options ${CMAKE_CXX_COMPILE_OPTIONS_IPO})  # what CMake adds for it
endif()
string(JOIN " " orehold_flags ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type_upper}} ${orehold_options})
target_compile_definitions(orehold_app PRIVATE
  OREHOLD_RELEASE="${PROJECT_VERSION}"
  OREHOLD_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
  OREHOLD_FLAGS="${orehold_flags}"
  OREHOLD_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
set(build_version_h ${CMAKE_BINARY_DIR}/generated/build_version.h)
add_custom_target(orehold_build_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${build_version_h}
          -P ${PROJECT_SOURCE_DIR}/tools/build_version.cmake
  BYPRODUCTS ${build_version_h}
  COMMENT "git describe for the build's version")
add_dependencies(orehold_app orehold_build_version)
target_include_directories(orehold_app PRIVATE ${CMAKE_BINARY_DIR}/generated)
find_package(Threads REQUIRED)
target_link_libraries(orehold_app PUBLIC orehold_core orehold_output Threads::Threads tomlplusplus::tomlplusplus
                      nlohmann_json::nlohmann_json CLI11::CLI11)

add_executable(orehold app/main.cpp)
target_link_libraries(orehold PRIVATE orehold_app)

add_executable(orehold_bench tools/bench_src/orehold_bench.cpp tools/bench_src/bench_case.cpp)
target_link_libraries(orehold_bench PRIVATE orehold_app)

if(OREHOLD_FUZZ)
  foreach(target scenario checkpoint fill_state motion_csv lammps_dump)
    add_executable(fuzz_${target} tests/fuzz/fuzz_${target}.cpp)
    target_link_libraries(fuzz_${target} PRIVATE orehold_app)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_compile_definitions(fuzz_${target} PRIVATE OREHOLD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endforeach()
endif()

if(OREHOLD_BUILD_TESTS)
  enable_testing()
  find_package(doctest REQUIRED)
  add_executable(orehold_tests
    tests/main.cpp
    tests/test_box.cpp
    tests/test_broadphase.cpp
    tests/test_checkpoint.cpp
    tests/test_fill_state.cpp
    tests/test_contact_law.cpp
    tests/test_lammps_export.cpp
    tests/test_disc_on_wall.cpp
    tests/test_energy.cpp
    tests/test_energy_hertz.cpp
    tests/test_loading_rig.cpp
    tests/test_motion.cpp
    tests/test_motion_frames.cpp
    tests/test_expectations.cpp
    tests/test_file_server.cpp
    tests/test_fill_region.cpp
    tests/test_forecast.cpp
    tests/test_hold.cpp
    tests/test_outputs.cpp
    tests/test_paper_short.cpp
    tests/test_polygon_clip.cpp
    tests/test_polygons.cpp
    tests/test_sin_cos.cpp
    tests/test_pour.cpp
    tests/test_rolling.cpp
    tests/test_reorder.cpp
    tests/test_rules.cpp
    tests/test_run.cpp
    tests/test_run_figures.cpp
    tests/test_run_page.cpp
    tests/test_scenario_errors.cpp
    tests/test_settle_record.cpp
    tests/test_threads.cpp
    tests/test_box2d_contained.cpp
    tests/test_pressure_history.cpp
    tests/test_shift_detector.cpp
    tests/test_sphere.cpp
    tests/test_tilt.cpp
    tests/test_surface_fit.cpp
    tests/test_sweep.cpp
    tests/test_two_discs.cpp
    tests/test_materials.cpp
    tests/test_contact_memory.cpp
  )
  target_link_libraries(orehold_tests PRIVATE orehold_app doctest::doctest)
  target_compile_definitions(orehold_tests PRIVATE OREHOLD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # Every adapters header, for tests/test_box2d_contained.cpp (a new header is checked too).
  file(GLOB _orehold_adapter_headers RELATIVE ${PROJECT_SOURCE_DIR}/adapters CONFIGURE_DEPENDS
       adapters/*.h adapters/*/*.h)
  set(_includes "")
  foreach(h ${_orehold_adapter_headers})
    string(APPEND _includes "#include \"${h}\"\n")
  endforeach()
  file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/generated/all_adapter_headers.h CONTENT "${_includes}")
  target_include_directories(orehold_tests PRIVATE ${CMAKE_BINARY_DIR}/generated)
  include(${doctest_DIR}/doctest.cmake)
  # Test cases in the doctest suite "slow" (settled packings of hundreds of particles) get the
  # ctest label `slow`, as the command-line runs below: tools/sanitize leaves them out.
  doctest_discover_tests(orehold_tests ADD_LABELS 1)

  # The python3 first on PATH (e.g. pyenv) may lack the modules a test needs while Debian's has
  # them (python3-vtk9, python3-matplotlib): take the first that imports them; without one the
  # test fails.
  find_program(_orehold_path_python python3)
  function(orehold_python_with var imports)
    set(${var} /usr/bin/python3 PARENT_SCOPE)
    foreach(py ${_orehold_path_python} /usr/bin/python3)
      execute_process(COMMAND ${py} -c "import ${imports}" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
      if(rc EQUAL 0)
        set(${var} ${py} PARENT_SCOPE)
        return()
      endif()
    endforeach()
  endfunction()
  orehold_python_with(OREHOLD_VTK_PYTHON "vtkmodules.vtkIOXML, numpy")
  orehold_python_with(OREHOLD_PLOT_PYTHON "matplotlib.image, numpy")
  add_test(NAME cli COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli_test.sh $<TARGET_FILE:orehold>
           ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/cli_test)
  add_test(NAME sweep_cli COMMAND bash ${PROJECT_SOURCE_DIR}/tests/sweep_cli_test.sh $<TARGET_FILE:orehold>
           ${CMAKE_BINARY_DIR}/sweep_cli_test)
  # orehold against LAMMPS (Debian's lammps, from tools/setup); skipped where lmp is missing.
  add_test(NAME lammps_crosscheck
           COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/lammps_crosscheck.py $<TARGET_FILE:orehold>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/lammps_crosscheck)
  set_tests_properties(lammps_crosscheck PROPERTIES SKIP_RETURN_CODE 77)
  add_test(NAME kill_resume COMMAND bash ${PROJECT_SOURCE_DIR}/tests/kill_test.sh $<TARGET_FILE:orehold>
           ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/kill_test 3)
  # Command-line runs of real scenarios: run in the Release build, left out of the sanitizer build.
  set_tests_properties(cli kill_resume PROPERTIES LABELS slow)
  add_executable(write_sample_outputs tests/write_sample_outputs.cpp)
  target_link_libraries(write_sample_outputs PRIVATE orehold_output)
  add_test(NAME vtk_readback
           COMMAND ${OREHOLD_VTK_PYTHON} ${PROJECT_SOURCE_DIR}/tests/vtk_readback.py
                   $<TARGET_FILE:write_sample_outputs> ${CMAKE_BINARY_DIR}/vtk_readback)
  # The run page in headless chromium (skipped, exit 77, where chromium is missing).
  add_test(NAME page_in_browser
           COMMAND ${OREHOLD_PLOT_PYTHON} ${PROJECT_SOURCE_DIR}/tests/page_test.py $<TARGET_FILE:orehold>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/page_test)
  # Labelled slow: its runs take minutes under the sanitizers (tools/sanitize leaves it out; the
  # server's code is in the sanitized suite through test_file_server.cpp).
  set_tests_properties(page_in_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 400 LABELS slow)
  add_test(NAME runs_index COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/runs_index_test.py ${PROJECT_SOURCE_DIR}
                                   ${CMAKE_BINARY_DIR}/runs_index_test)
  # orehold_bench's options, rows and wide tiling on small cases; tools/bench's LAMMPS log parser.
  add_test(NAME bench_smoke COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/bench_smoke_test.py
                                    $<TARGET_FILE:orehold_bench> ${CMAKE_BINARY_DIR}/bench_smoke)
  add_test(NAME lammps_log COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/lammps_log_test.py ${PROJECT_SOURCE_DIR})
  set_tests_properties(bench_smoke lammps_log PROPERTIES LABELS bench)  # a few seconds: ctest -L bench
  orehold_python_with(OREHOLD_NUMPY_PYTHON numpy)
  add_test(NAME roll_study COMMAND ${OREHOLD_NUMPY_PYTHON} ${PROJECT_SOURCE_DIR}/tests/roll_study_test.py ${PROJECT_SOURCE_DIR}
                                   ${CMAKE_BINARY_DIR}/roll_study_test)
  # tools/roll_bins.py's per-bin analysis (crest = amplitude cos(lag), seeds' means) on made-up runs.
  add_test(NAME roll_bins COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/roll_bins_test.py ${PROJECT_SOURCE_DIR}
                                  ${CMAKE_BINARY_DIR}/roll_bins_test)
  # tools/calibration_study.py's rule (ranking, 2-SE ties, the Fig. 5 slope) on made-up statistics.
  add_test(NAME calibration_study COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/calibration_study_test.py ${PROJECT_SOURCE_DIR})
  # tools/paper_analysis.py (the report's statistics, Janssen, tilt increments) with known answers.
  add_test(NAME paper_analysis COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/paper_analysis_test.py ${PROJECT_SOURCE_DIR})
endif()
