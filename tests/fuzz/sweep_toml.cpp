// Fuzz target: a sweep file (TOML), read and expanded into its plan of runs.
#include "exp/sweep.hpp"
#include "fuzz_target.hpp"
#include "io/sweep_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace psim;
  fuzz::expect_clean([&] { make_plan(parse_sweep_toml(fuzz::text_of(data, size), "fuzz.toml")); });
  return 0;
}
