// A run's files (docs/outputs.md): the CSV writer's fields, and the folder written by one
// thread or several holds the same bytes as the files' contents in memory.
#include "io/results/network_outputs.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "io/csv.hpp"
#include "io/scenario_file.hpp"
#include "run/from_toml.hpp"
#include "run/pipeline.hpp"

namespace psim {
namespace {

namespace fs = std::filesystem;

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

// Quotes only where a field holds a comma, a quote or a newline (quotes doubled), NaN as an
// empty field, doubles in the shortest form that reads back to the same value.
TEST(CsvWriter, WritesFieldsAsTheyReadBack) {
  std::ostringstream os;
  CsvWriter w(os);
  w.header({"a", "b", "c", "d", "e", "f"});
  w.row(std::string("plain"), std::string("x,y"), "say \"hi\"", 0.1, std::numeric_limits<double>::quiet_NaN(),
        std::int64_t{-42});
  w.row(1e300, 1.0 / 3.0, 7, std::string_view("two\nlines"), std::string(), 2.5);
  EXPECT_EQ(os.str(),
            "a,b,c,d,e,f\n"
            "plain,\"x,y\",\"say \"\"hi\"\"\",0.1,,-42\n"
            "1e+300,0.3333333333333333,7,\"two\nlines\",,2.5\n");
  const auto rows = parse_csv(os.str());
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1][2], "say \"hi\"");
  EXPECT_EQ(rows[2][3], "two\nlines");
  EXPECT_EQ(std::stod(rows[2][1]), 1.0 / 3.0);
  EXPECT_EQ(CsvWriter::field(0.1), "0.1");
  EXPECT_EQ(CsvWriter::field(std::string("a\"b")), "\"a\"\"b\"");
}

// Every file of a run with platoons on and a time-space path: written by 1, 2 or 7 threads,
// each holds the bytes of its content in memory; trips.csv has a line per arrived trip.
TEST(NetworkOutputs, TheSameBytesOnAnyNumberOfThreads) {
  const ClassTable classes = build_class_table(default_class_specs(), "paper-table");
  const Scenario s =
      toml_scenario(read_scenario_file(std::string(PSIM_SOURCE_DIR) + "/tests/data/networks/junction.toml"), classes);
  RunOptions opt;
  opt.platoons = 1;
  const RunResult r = run_scenario(s, opt);
  ASSERT_GT(r.trips.size(), 100u);
  const NamedFiles expected = contents(network_output_files(r, s.reports));
  std::vector<std::string> names;
  for (const auto& [name, content] : expected) names.push_back(name);
  for (const char* n : {"trips.csv", "tripinfo.xml", "detectors.csv", "platoon_events.csv", "summary.json"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  const std::string& trips = expected.front().second;
  EXPECT_EQ(static_cast<std::size_t>(std::count(trips.begin(), trips.end(), '\n')), r.trips.size() + 1);

  const fs::path root = fs::temp_directory_path() / ("psim_outputs_" + std::to_string(::getpid()));
  fs::remove_all(root);
  for (const int threads : {1, 2, 7}) {
    const fs::path dir = root / std::to_string(threads);
    {
      OutputDir out(dir);
      write_network_outputs(out, r, s.reports, threads);
      out.commit("complete");
    }
    for (const auto& [name, content] : expected) EXPECT_EQ(read_all(dir / name), content) << name << ", " << threads;
  }
  fs::remove_all(root);
}

}  // namespace
}  // namespace psim
