cmake_minimum_required(VERSION 3.25)
project(platoonsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(PSIM_WERROR "Treat warnings as errors" OFF)
option(PSIM_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(PSIM_TSAN "Build with ThreadSanitizer (make test-tsan)" OFF)
option(PSIM_BUILD_TESTS "Build the test suite" ON)
option(PSIM_BUILD_BENCH "Build the benchmarks" ON)
option(PSIM_FUZZ "Build the fuzz targets with libFuzzer (clang; make fuzz)" OFF)
option(PSIM_BUILD_PYTHON "Build the Python package platoonsim (pybind11; docs/python.md)" ON)

add_compile_options(-Wall -Wextra)
# errno is never read: lets sqrt and friends compile to single instructions in the kernels
add_compile_options(-fno-math-errno)
if(PSIM_WERROR)
  add_compile_options(-Werror)
endif()
if(PSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(PSIM_TSAN)
  add_compile_options(-fsanitize=thread)
  add_link_options(-fsanitize=thread)
endif()
if(PSIM_FUZZ)
  # everything instrumented for coverage and checked by ASan and UBSan; the targets link libFuzzer
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(pugixml REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)

# The library: src/{core,model,net,sim,io,exp}; dependencies run one way
# core <- model <- net <- sim <- io <- run <- exp <- report, view (docs/engine.md).
file(GLOB_RECURSE PSIM_SOURCES CONFIGURE_DEPENDS src/*.cpp)
# The paper's sweep files and the network scenarios, embedded so that `platoonsim reproduce`
# and `platoonsim run NAME` need no files beside the binary.
file(GLOB PSIM_PAPER_SCENARIOS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/scenarios/paper/*.toml)
file(GLOB PSIM_NETWORK_SCENARIOS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/scenarios/arterial/*.toml)
# psim_embed(OUT FUNCTION FILES...): OUT defines psim::FUNCTION() holding the files.
function(psim_embed out function)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${out} -DFUNCTION=${function} "-DFILES=${ARGN}" -P
            ${CMAKE_SOURCE_DIR}/cmake/embed_files.cmake
    DEPENDS ${ARGN} ${CMAKE_SOURCE_DIR}/cmake/embed_files.cmake
    COMMENT "Embedding ${function}"
    VERBATIM)
endfunction()
set(PSIM_EMBEDDED ${CMAKE_BINARY_DIR}/generated/embedded_scenarios.cpp
                  ${CMAKE_BINARY_DIR}/generated/embedded_networks.cpp
                  ${CMAKE_BINARY_DIR}/generated/embedded_view_assets.cpp)
psim_embed(${CMAKE_BINARY_DIR}/generated/embedded_scenarios.cpp embedded_paper_scenarios ${PSIM_PAPER_SCENARIOS})
psim_embed(${CMAKE_BINARY_DIR}/generated/embedded_networks.cpp embedded_network_scenarios ${PSIM_NETWORK_SCENARIOS})
# The viewer's script and style, for the self-contained page of `platoonsim view` (src/view).
psim_embed(${CMAKE_BINARY_DIR}/generated/embedded_view_assets.cpp embedded_view_assets
           ${CMAKE_SOURCE_DIR}/src/view/assets/viewer_core.js ${CMAKE_SOURCE_DIR}/src/view/assets/viewer_ui.js
           ${CMAKE_SOURCE_DIR}/src/view/assets/viewer.css)
add_library(platoonsim_core STATIC ${PSIM_SOURCES} ${PSIM_EMBEDDED})
target_include_directories(platoonsim_core PUBLIC src)
# position-independent, for the Python module; without interposition its calls stay inlined
set_target_properties(platoonsim_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(platoonsim_core PRIVATE -fno-semantic-interposition)
endif()
target_link_libraries(platoonsim_core PUBLIC fmt::fmt nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus
                                             pugixml::pugixml ZLIB::ZLIB Threads::Threads)
# The vectorized kernel loops (src/sim/accel_batch.cpp): the kernels have no branches, and
# without FP-trap semantics the compiler may evaluate both sides of a selection; the vector
# exp/log/tanh come from glibc's libmvec.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(src/sim/accel_batch.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math;-fopt-info-vec-missed=${CMAKE_BINARY_DIR}/vectorize.log")
else()
  set_source_files_properties(src/sim/accel_batch.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math")
endif()
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64")
  target_link_libraries(platoonsim_core PUBLIC mvec)
endif()
# Its kernels are cloned per instruction set and picked by a resolver that the loader runs
# before ThreadSanitizer's runtime is up: that file stays uninstrumented (it starts no threads
# and shares nothing; its callers are checked).
if(PSIM_TSAN)
  set_property(SOURCE src/sim/accel_batch.cpp APPEND PROPERTY COMPILE_OPTIONS "-fno-sanitize=thread")
endif()

# The command line as a library (run_cli), so that the command-line fuzz target runs it too.
file(GLOB PSIM_APP_SOURCES CONFIGURE_DEPENDS apps/platoonsim/*.cpp)
list(FILTER PSIM_APP_SOURCES EXCLUDE REGEX "/main\\.cpp$")
add_library(platoonsim_cli STATIC ${PSIM_APP_SOURCES})
target_include_directories(platoonsim_cli PUBLIC apps/platoonsim)
target_link_libraries(platoonsim_cli PUBLIC platoonsim_core CLI11::CLI11)
target_compile_definitions(platoonsim_cli PRIVATE PSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_executable(platoonsim apps/platoonsim/main.cpp)
target_link_libraries(platoonsim PRIVATE platoonsim_cli)

# mimalloc: the program's allocator, on when found (not under the sanitizers, which bring their
# own), with 2 MiB pages: reading a city's files and its vehicle columns then takes far fewer
# page faults and TLB misses (docs/performance.md, "Memory pages"). Only the program links it;
# the library and the Python module keep the allocator of the process that loads them.
option(PSIM_WITH_MIMALLOC "Link the platoonsim program with mimalloc" ON)
if(PSIM_WITH_MIMALLOC AND NOT PSIM_SANITIZE AND NOT PSIM_TSAN AND NOT PSIM_FUZZ)
  find_package(mimalloc 2.0 QUIET)
endif()
if(PSIM_WITH_MIMALLOC AND mimalloc_FOUND AND NOT PSIM_SANITIZE AND NOT PSIM_TSAN AND NOT PSIM_FUZZ)
  target_link_libraries(platoonsim PRIVATE mimalloc)
  target_compile_definitions(platoonsim PRIVATE PSIM_HAVE_MIMALLOC=1)
  message(STATUS "platoonsim: mimalloc enabled")
else()
  message(STATUS "platoonsim: mimalloc disabled (the C library's allocator)")
endif()

# MPI: a build option, on when found (sweeps split over ranks under mpirun).
option(PSIM_WITH_MPI "Build with MPI support for sweeps" ON)
if(PSIM_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
if(PSIM_WITH_MPI AND MPI_CXX_FOUND)
  target_link_libraries(platoonsim_cli PUBLIC MPI::MPI_CXX)
  target_compile_definitions(platoonsim_cli PRIVATE PSIM_HAVE_MPI=1)
  set(PSIM_MPIEXEC "${MPIEXEC_EXECUTABLE}")
  message(STATUS "platoonsim: MPI enabled (${MPIEXEC_EXECUTABLE})")
else()
  set(PSIM_MPIEXEC "")
  message(STATUS "platoonsim: MPI disabled")
endif()

if(PSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PSIM_BUILD_TESTS OR PSIM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(PSIM_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(PSIM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(platoonsim_bench bench/lane_step_bench.cpp bench/arterial_bench.cpp bench/machine_bench.cpp)
  target_link_libraries(platoonsim_bench PRIVATE platoonsim_core benchmark::benchmark)
endif()
