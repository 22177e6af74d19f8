// Output folders that cannot mislead (docs/outputs.md, "Output folders"): a run lists its files
// in manifest.json, a new run replaces the whole set of an earlier one, files platoonsim did not
// write are never deleted (and their folder is refused unless --keep-other-files), and a run
// stopped by gridlock writes what it has, marked by its status.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <set>

#include "cli_util.hpp"

namespace psim::test {
namespace {

const std::string kJunction = std::string(PSIM_SOURCE_DIR) + "/tests/data/networks/junction.toml";

std::set<std::string> listing(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

nlohmann::json manifest(const fs::path& dir) { return nlohmann::json::parse(slurp(dir / "manifest.json")); }

std::set<std::string> manifest_set(const fs::path& dir) {
  std::set<std::string> out;
  const nlohmann::json m = manifest(dir);
  for (const auto& f : m["files"]) out.insert(f.get<std::string>());
  return out;
}

TEST(OutputFolder, TheManifestListsEveryFileOfTheRun) {
  const fs::path d = scratch("manifest");
  const CmdResult r = run_cli("run " + kJunction + " --end 120 --out " + d.string());
  ASSERT_EQ(r.status, 0) << r.err;
  std::set<std::string> files = manifest_set(d);
  EXPECT_TRUE(files.count("trips.csv") && files.count("summary.json") && files.count("collisions.csv"));
  files.insert("manifest.json");
  EXPECT_EQ(files, listing(d));  // every file of the folder, and only those
  EXPECT_EQ(manifest(d)["status"], "complete");
  EXPECT_EQ(nlohmann::json::parse(slurp(d / "summary.json"))["status"], "complete");
}

TEST(OutputFolder, ANewRunReplacesTheWholeSetOfTheEarlierOne) {
  const fs::path d = scratch("replace");
  ASSERT_EQ(run_cli("run " + kJunction + " --end 120 --platoons on --share 50 --out " + d.string()).status, 0);
  ASSERT_TRUE(fs::exists(d / "platoon_events.csv"));
  const CmdResult r = run_cli("run " + kJunction + " --end 120 --platoons off --out " + d.string());
  ASSERT_EQ(r.status, 0) << r.err;
  // the platoon files of the first run are stale: gone, not left beside the new trips
  EXPECT_FALSE(fs::exists(d / "platoon_events.csv"));
  EXPECT_FALSE(fs::exists(d / "platoon_sizes.csv"));
  std::set<std::string> files = manifest_set(d);
  files.insert("manifest.json");
  EXPECT_EQ(files, listing(d));
}

TEST(OutputFolder, FilesPlatoonsimDidNotWriteAreKeptAndTheirFolderRefused) {
  const fs::path d = scratch("foreign");
  write_text(d / "notes.txt", "mine\n");
  const CmdResult refused = run_cli("run " + kJunction + " --end 60 --out " + d.string());
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("notes.txt"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("--keep-other-files"), std::string::npos) << refused.err;
  EXPECT_EQ(listing(d), std::set<std::string>{"notes.txt"});  // nothing written

  const CmdResult asked = run_cli("run " + kJunction + " --end 60 --keep-other-files --out " + d.string());
  ASSERT_EQ(asked.status, 0) << asked.err;
  EXPECT_EQ(slurp(d / "notes.txt"), "mine\n");
  EXPECT_FALSE(manifest_set(d).count("notes.txt"));
  // a second run replaces its own files and keeps the other one, when asked again
  EXPECT_EQ(run_cli("run " + kJunction + " --end 60 --out " + d.string()).status, 2);
  ASSERT_EQ(run_cli("run " + kJunction + " --end 90 --keep-other-files --out " + d.string()).status, 0);
  EXPECT_EQ(slurp(d / "notes.txt"), "mine\n");
  // a file of a name the run writes is not replaced, even when asked: refused before the run
  const fs::path e = scratch("foreign_same_name");
  write_text(e / "trips.csv", "my own trips\n");
  const CmdResult same = run_cli("run " + kJunction + " --end 60 --keep-other-files --out " + e.string());
  EXPECT_EQ(same.status, 2);
  EXPECT_NE(same.err.find("trips.csv, which platoonsim did not write and this run would replace"), std::string::npos)
      << same.err;
  EXPECT_EQ(slurp(e / "trips.csv"), "my own trips\n");
}

TEST(OutputFolder, AManifestThatIsNotOursIsRefused) {
  const fs::path d = scratch("bad_manifest");
  write_text(d / "manifest.json", R"({"files": ["../../etc/passwd"]})");
  const CmdResult r = run_cli("run " + kJunction + " --end 60 --out " + d.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("manifest.json"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not a platoonsim manifest"), std::string::npos) << r.err;
}

// The junction with gridlock_time = 30 s, less than a side street's red (42 s of the 60 s
// cycle): the first vehicle to stop there stops the run.
TEST(OutputFolder, AGridlockedRunWritesWhatItHasAndSaysSo) {
  std::string toml = slurp(kJunction);
  toml.replace(toml.find("end = 900"), 9, "end = 900\ngridlock_time = 30");
  const fs::path scn = scratch("gridlock") / "gridlock.toml";
  write_text(scn, toml);
  const fs::path d = scratch("gridlock_out");
  const CmdResult r = run_cli("run " + scn.string() + " --out " + d.string());
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("gridlock"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(d.string()), std::string::npos) << r.err;
  const auto summary = nlohmann::json::parse(slurp(d / "summary.json"));
  EXPECT_EQ(summary["status"], "gridlock");
  EXPECT_NE(summary["stop_message"].get<std::string>().find("stood for 30 s"), std::string::npos);
  EXPECT_EQ(manifest(d)["status"], "gridlock");
  // the trips that arrived before the stop are there: the main road kept moving
  EXPECT_GT(summary["arrived"].get<int>(), 0);
  EXPECT_LT(summary["sim_time"].get<double>(), 900.0);
  EXPECT_TRUE(fs::exists(d / "trips.csv"));
}

// `view` and `plot` add their files to the run's set: the run's own command and status stay in
// the manifest, and a folder without the FCD output is refused, naming the file.
TEST(OutputFolder, ViewAddsItsPageToTheRunsSet) {
  const fs::path d = scratch("view_manifest");
  ASSERT_EQ(run_cli("run " + kJunction + " --end 60 --out " + d.string()).status, 0);
  const CmdResult no_fcd = run_cli("view " + d.string());
  EXPECT_EQ(no_fcd.status, 2);
  EXPECT_NE(no_fcd.err.find("fcd.npz"), std::string::npos) << no_fcd.err;
  ASSERT_EQ(run_cli("run " + kJunction + " --end 60 --fcd --out " + d.string()).status, 0);
  const CmdResult r = run_cli("view " + d.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto m = manifest(d);
  EXPECT_TRUE(manifest_set(d).count("view.html"));
  EXPECT_TRUE(manifest_set(d).count("fcd.npz"));
  EXPECT_EQ(m["status"], "complete");
  EXPECT_NE(m["command"].get<std::string>().find("platoonsim run"), std::string::npos);
  std::set<std::string> files = manifest_set(d);
  files.insert("manifest.json");
  EXPECT_EQ(files, listing(d));
  // a truncated fcd.npz is bad input, named
  const std::string npz = slurp(d / "fcd.npz");
  write_text(d / "fcd.npz", npz.substr(0, npz.size() / 2));
  const CmdResult bad = run_cli("view " + d.string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("fcd.npz: error:"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace psim::test
