# Fuzz targets of the input readers (docs/reliability.md, "Fuzzing"). In the normal build each
# target is linked with replay_main.cpp and the test suite replays its seed corpus and saved
# regressions through it; with PSIM_FUZZ (clang, `make fuzz`) the same targets are linked with
# libFuzzer.
set(PSIM_FUZZ_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(PSIM_DATA ${CMAKE_SOURCE_DIR}/tests/data)
# target name and its seed corpus: the project's own files of that kind
set(PSIM_FUZZ_SEEDS_scenario_toml ${PSIM_DATA}/networks ${CMAKE_SOURCE_DIR}/scenarios/arterial)
set(PSIM_FUZZ_SEEDS_sweep_toml ${CMAKE_SOURCE_DIR}/scenarios/paper ${CMAKE_SOURCE_DIR}/tests/scenario/bad_sweep_axis/sweep.toml)
set(PSIM_FUZZ_SEEDS_class_toml ${PSIM_FUZZ_DIR}/seeds/class_toml ${PSIM_DATA}/sumo/krauss_sigma0.toml)
set(PSIM_FUZZ_SEEDS_sumo_net ${PSIM_DATA}/sumo/tiny.net.xml ${PSIM_DATA}/sumo/grid3.net.xml
                             ${PSIM_DATA}/sumo/grid3_no_internal.net.xml ${PSIM_DATA}/sumo/spider.net.xml)
set(PSIM_FUZZ_SEEDS_sumo_routes ${PSIM_DATA}/sumo/tiny.rou.xml)
set(PSIM_FUZZ_SEEDS_sumo_additional ${PSIM_FUZZ_DIR}/seeds/sumo_additional)
set(PSIM_FUZZ_SEEDS_sumocfg ${PSIM_DATA}/sumo/tiny.sumocfg)
set(PSIM_FUZZ_SEEDS_cli ${PSIM_FUZZ_DIR}/seeds/cli)
set(PSIM_FUZZ_SEEDS_fcd_npz ${PSIM_FUZZ_DIR}/seeds/fcd_npz)
set(PSIM_FUZZ_TARGETS scenario_toml sweep_toml class_toml sumo_net sumo_routes sumo_additional sumocfg cli fcd_npz)

foreach(t ${PSIM_FUZZ_TARGETS})
  add_executable(fuzz_${t} ${t}.cpp)
  target_link_libraries(fuzz_${t} PRIVATE platoonsim_core)
  if(t STREQUAL "cli")
    target_link_libraries(fuzz_${t} PRIVATE platoonsim_cli)
  endif()
  target_compile_definitions(fuzz_${t} PRIVATE PSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  if(PSIM_FUZZ)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(fuzz_${t} PRIVATE replay_main.cpp)
    add_test(NAME Fuzz.${t} COMMAND fuzz_${t} ${PSIM_FUZZ_SEEDS_${t}} ${PSIM_FUZZ_DIR}/regressions/${t})
    set_tests_properties(Fuzz.${t} PROPERTIES LABELS unit)
  endif()
  # the seed folders, one per line, for scripts/fuzz.sh
  list(JOIN PSIM_FUZZ_SEEDS_${t} "\n" seeds)
  file(WRITE ${CMAKE_BINARY_DIR}/fuzz/${t}.seeds "${seeds}\n")
endforeach()
