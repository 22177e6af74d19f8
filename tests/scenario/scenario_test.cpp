// Scenario regressions: every folder of tests/scenario/ is a command line and what it must
// produce (README.md there). PSIM_UPDATE_GOLDEN=1 rewrites the expected files instead.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "../cli/cli_util.hpp"

namespace {

using namespace psim::test;

const fs::path kCases = fs::path(PSIM_SOURCE_DIR) / "tests" / "scenario";

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t p = 0; (p = s.find(from, p)) != std::string::npos; p += to.size()) s.replace(p, from.size(), to);
  return s;
}

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) rows.push_back(split_csv_line(line));
  return rows;
}

// Field by field: numbers within 1e-9 relative or 1e-12 absolute, text exactly.
void expect_csv_close(const std::string& name, const std::string& got, const std::string& want) {
  const auto g = csv_rows(got), w = csv_rows(want);
  ASSERT_EQ(g.size(), w.size()) << name << ": row count";
  for (std::size_t r = 0; r < w.size(); ++r) {
    ASSERT_EQ(g[r].size(), w[r].size()) << name << " row " << r;
    for (std::size_t c = 0; c < w[r].size(); ++c) {
      char* end_g = nullptr;
      char* end_w = nullptr;
      const double x = std::strtod(g[r][c].c_str(), &end_g), y = std::strtod(w[r][c].c_str(), &end_w);
      const bool numbers = !w[r][c].empty() && *end_w == '\0' && !g[r][c].empty() && *end_g == '\0';
      if (numbers)
        EXPECT_LE(std::abs(x - y), std::max(1e-12, 1e-9 * std::abs(y))) << name << " row " << r << " col " << c;
      else
        EXPECT_EQ(g[r][c], w[r][c]) << name << " row " << r << " col " << c;
    }
  }
}

class Scenario : public ::testing::TestWithParam<std::string> {};

TEST_P(Scenario, MatchesExpected) {
  const fs::path dir = kCases / GetParam();
  const fs::path expected = dir / "expected";
  const fs::path out = scratch("scenario_" + GetParam());
  std::string args = slurp(dir / "args.txt");
  args = replace_all(replace_all(args.substr(0, args.find('\n')), "{out}", out.string()), "{dir}", dir.string());
  args = replace_all(args, "{src}", PSIM_SOURCE_DIR);
  const CmdResult r = run_cli(args);
  const std::string err = replace_all(replace_all(r.err, out.string(), "{out}"), dir.string(), "{dir}");
  const int want_status = fs::exists(expected / "status") ? std::stoi(slurp(expected / "status")) : 0;

  if (std::getenv("PSIM_UPDATE_GOLDEN")) {
    if (r.status != 0) write_text(expected / "status", std::to_string(r.status) + "\n");
    if (!err.empty()) write_text(expected / "stderr.txt", err);
    // the CSV files a case compares are the ones its expected/ folder already holds
    for (const auto& f : fs::directory_iterator(expected))
      if (f.path().extension() == ".csv")
        fs::copy_file(out / f.path().filename(), f.path(), fs::copy_options::overwrite_existing);
    GTEST_SKIP() << "expected files of " << GetParam() << " rewritten";
  }
  EXPECT_EQ(r.status, want_status) << err;
  if (fs::exists(expected / "stderr.txt")) {
    EXPECT_EQ(err, slurp(expected / "stderr.txt"));
  }
  int compared = 0;
  for (const auto& f : fs::directory_iterator(expected)) {
    if (f.path().extension() != ".csv") continue;
    expect_csv_close(f.path().filename().string(), slurp(out / f.path().filename()), slurp(f.path()));
    ++compared;
  }
  // a bad-input case leaves no output; a good one has something to compare
  if (want_status != 0) {
    EXPECT_FALSE(fs::exists(out) && !fs::is_empty(out)) << "output written on bad input";
  } else {
    EXPECT_GT(compared, 0) << "no expected CSV for " << GetParam();
  }
}

std::vector<std::string> case_names() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(kCases))
    if (e.is_directory()) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

INSTANTIATE_TEST_SUITE_P(Cases, Scenario, ::testing::ValuesIn(case_names()),
                         [](const auto& info) { return info.param; });

}  // namespace
