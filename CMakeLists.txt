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
option(PSIM_BUILD_TESTS "Build the test suite" ON)
option(PSIM_BUILD_BENCH "Build the benchmarks" ON)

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

find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# The library: src/{core,model,net,sim,io,exp}; dependencies run one way
# core <- model <- net <- sim <- io <- exp (CONVENTIONS).
file(GLOB_RECURSE PSIM_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(platoonsim_core STATIC ${PSIM_SOURCES})
target_include_directories(platoonsim_core PUBLIC src)
target_link_libraries(platoonsim_core PUBLIC fmt::fmt nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus
                                             Threads::Threads)

file(GLOB PSIM_APP_SOURCES CONFIGURE_DEPENDS apps/platoonsim/*.cpp)
add_executable(platoonsim ${PSIM_APP_SOURCES})
target_link_libraries(platoonsim PRIVATE platoonsim_core CLI11::CLI11)
target_compile_definitions(platoonsim PRIVATE PSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

if(PSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PSIM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(platoonsim_bench bench/lane_step_bench.cpp)
  target_link_libraries(platoonsim_bench PRIVATE platoonsim_core benchmark::benchmark)
endif()
