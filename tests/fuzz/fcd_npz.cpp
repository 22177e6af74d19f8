// Fuzz target: a run's fcd.npz, read by the viewer into its page (src/view/page.cpp), beside a
// network.json with no lanes.
#include <fstream>

#include "fuzz_target.hpp"
#include "view/page.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace psim;
  const std::filesystem::path npz = fuzz::write_input("fcd.npz", data, size);
  std::ofstream(npz.parent_path() / "network.json") << R"({"lanes": [], "signals": [], "stop_lines": []})";
  fuzz::expect_clean([&] { view_page(npz.parent_path(), {}); });
  return 0;
}
