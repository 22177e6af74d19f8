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
