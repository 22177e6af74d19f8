// The layers of src/ (docs/engine.md, "Layout"): every include of a project header points to
// the same layer or a lower one.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>

namespace {

namespace fs = std::filesystem;

TEST(Layers, IncludesPointDown) {
  const std::vector<std::string> order = {"core", "model", "net", "sim", "io", "run", "exp", "report", "view"};
  std::map<std::string, int> rank;
  for (std::size_t k = 0; k < order.size(); ++k) rank[order[k]] = static_cast<int>(k);
  const fs::path src = fs::path(PSIM_SOURCE_DIR) / "src";
  const std::regex include(R"re(^\s*#include\s+"([a-z_]+)/)re");
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(src)) {
    if (!e.is_regular_file()) continue;
    const std::string layer = fs::relative(e.path(), src).begin()->string();
    ASSERT_TRUE(rank.count(layer)) << "a folder of src/ outside the layers: " << layer;
    ++files;
    std::ifstream in(e.path());
    for (std::string line; std::getline(in, line);) {
      std::smatch m;
      if (!std::regex_search(line, m, include) || !rank.count(m[1])) continue;
      EXPECT_LE(rank[m[1]], rank[layer]) << e.path().string() << ": " << line;
    }
  }
  EXPECT_GT(files, 50);
}

}  // namespace
