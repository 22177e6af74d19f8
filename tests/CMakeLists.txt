find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB_RECURSE PSIM_TEST_SOURCES CONFIGURE_DEPENDS unit/*.cpp cli/*.cpp scenario/*.cpp)
add_executable(platoonsim_tests ${PSIM_TEST_SOURCES})
target_link_libraries(platoonsim_tests PRIVATE platoonsim_core GTest::gtest GTest::gtest_main)
target_compile_definitions(platoonsim_tests PRIVATE PSIM_BINARY="$<TARGET_FILE:platoonsim>"
                                                    PSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                    PSIM_MPIEXEC="${PSIM_MPIEXEC}")
add_dependencies(platoonsim_tests platoonsim)
gtest_discover_tests(platoonsim_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# Round trip (docs/sumo.md): the arterial with Krauss (sigma 0) exported, run by netconvert and sumo,
# and by platoonsim; mean durations within 20 % of SUMO's (docs/sumo.md). About a minute: "slow".
add_test(NAME SumoRoundTrip.Arterial
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/sumo/compare.py arterial --out ${CMAKE_BINARY_DIR}/sumo_round_trip
                 --classes ${CMAKE_SOURCE_DIR}/tests/data/sumo/krauss_sigma0.toml --tolerance 0.20
                 --platoonsim $<TARGET_FILE:platoonsim>)
set_tests_properties(SumoRoundTrip.Arterial PROPERTIES LABELS slow SKIP_RETURN_CODE 77)

# The green wave (docs/sumo.md, "Side by side at several step sizes"): the arterial exported
# with the ordinary class as IDM, SUMO and platoonsim at 1, 0.5 and 0.1 s steps; the through
# route and the all-trip mean within 10 % of SUMO's at each, the through route within 5 % of
# itself over the step sizes, no collision. About three minutes: "slow".
add_test(NAME SumoArterial.GreenWave
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/sumo/green_wave.py --out ${CMAKE_BINARY_DIR}/green_wave
                 --platoonsim $<TARGET_FILE:platoonsim> --tolerance 0.10 --spread 0.05)
set_tests_properties(SumoArterial.GreenWave PROPERTIES LABELS slow SKIP_RETURN_CODE 77
                     ENVIRONMENT SUMO_HOME=/usr/share/sumo)

# Generated networks (docs/sumo.md, "Generated networks"): netgenerate grid, spider and random
# networks with randomTrips demand, SUMO and platoonsim at 1, 0.5 and 0.1 s steps; mean
# durations within 5 % of SUMO's and no collision. About a minute: "slow".
add_test(NAME SumoGenerated.Networks
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/sumo/generated_networks.py --out ${CMAKE_BINARY_DIR}/generated
                 --platoonsim $<TARGET_FILE:platoonsim> --tolerance 0.05)
set_tests_properties(SumoGenerated.Networks PROPERTIES LABELS slow SKIP_RETURN_CODE 77
                     ENVIRONMENT SUMO_HOME=/usr/share/sumo)

# SUMO's own tools read the fcd.xml of a scenario-file run (docs/outputs.md, "FCD"): xml2csv.py,
# validating against SUMO's schema, gives the same records as fcd.npz. A few seconds.
add_test(NAME Outputs.FcdReadBySumoTools
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/outputs/fcd_sumo_tools.py --platoonsim $<TARGET_FILE:platoonsim>
                 --scenario ${CMAKE_SOURCE_DIR}/tests/data/networks/junction.toml)
set_tests_properties(Outputs.FcdReadBySumoTools PROPERTIES LABELS unit SKIP_RETURN_CODE 77
                     ENVIRONMENT SUMO_HOME=/usr/share/sumo)

# The viewer (docs/viewer.md): its logic under node's test runner, and the page in headless
# Chromium (vehicles drawn at their positions, a stop line changing colour after a seek).
find_program(PSIM_NODE node)
if(PSIM_NODE)
  add_test(NAME View.CoreLogic COMMAND ${PSIM_NODE} --test ${CMAKE_SOURCE_DIR}/tests/view/)
  set_tests_properties(View.CoreLogic PROPERTIES LABELS unit)
else()
  message(WARNING "node not found: the viewer's logic is not tested (scripts/install_deps.sh installs nodejs)")
endif()
add_test(NAME View.Chromium
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/view/viewer_screenshot.py --platoonsim $<TARGET_FILE:platoonsim>
                 --scenario ${CMAKE_SOURCE_DIR}/tests/data/networks/junction.toml)
set_tests_properties(View.Chromium PROPERTIES LABELS unit SKIP_RETURN_CODE 77)

# `platoonsim plot` and its drawing code (docs/plots.md): the time-space record along a path,
# and the command on a run of the test junction.
add_test(NAME Plots.RunFigures COMMAND /usr/bin/python3 -m pytest -q ${CMAKE_SOURCE_DIR}/tests/plots)
set_tests_properties(Plots.RunFigures PROPERTIES LABELS unit ENVIRONMENT PSIM_BINARY=$<TARGET_FILE:platoonsim>)

# The per-edge agreement score and the origin table of tools/sumo/side_by_side.py, and the change
# counting of tools/sumo/lane_change_reasons.py (docs/sumo.md), on times, trips and lane
# observations known by hand.
add_test(NAME Tools.SumoComparison COMMAND /usr/bin/python3 -m pytest -q ${CMAKE_SOURCE_DIR}/tests/tools)
set_tests_properties(Tools.SumoComparison PROPERTIES LABELS unit)

# The step on threads (docs/engine.md, "Threads"): byte-identical outputs, FCD included, for 1, 2
# and 7 threads on the 10 000-vehicle netgenerate grid of bench/scale. About a minute: "slow".
add_test(NAME Threads.CityGridByteIdentical
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/scale/threads_identical.py --platoonsim $<TARGET_FILE:platoonsim>
                 --out ${CMAKE_BINARY_DIR}/threads_grid)
set_tests_properties(Threads.CityGridByteIdentical PROPERTIES LABELS slow SKIP_RETURN_CODE 77
                     ENVIRONMENT SUMO_HOME=/usr/share/sumo)
