// Fuzz target: a class file (TOML), read over the default classes and built into a class table.
#include "fuzz_target.hpp"
#include "io/class_file.hpp"
#include "model/vehicle_class.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace psim;
  fuzz::expect_clean([&] {
    build_class_table(parse_class_toml(fuzz::text_of(data, size), "fuzz.toml", default_class_specs()), "paper-table");
  });
  return 0;
}
