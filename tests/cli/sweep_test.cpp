// platoonsim sweep end to end, for queue-discharge and network runs: the same bytes on 1, 2
// and 7 threads and on 2 MPI ranks (with and without platoon management); a sweep killed with
// SIGKILL part-way and resumed gives the files of an uninterrupted one; bad sweep files get
// exit status 2 and no output; files in the output folder that platoonsim did not write are kept.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>

#include <chrono>
#include <thread>

#include "cli_util.hpp"

extern char** environ;

namespace {

using namespace psim::test;

const char* kDeterminism = R"(
[experiment]
name = "determinism"
kind = "discharge"
[sweep]
downstream = ["free", "red"]
equipped = ["acc", "cacc"]
penetration = [25, 50, 75]
platoons = ["off", "on"]
[replicates]
count = 10
[output]
detector = true
)";

// A network sweep on the junction of tests/data/networks: shares, classes and platoon
// management, two demand replicates each, with the per-run files.
const std::string kNetworkSweep = R"(
[experiment]
name = "network_determinism"
kind = "network"
[base]
scenario = ")" + std::string(PSIM_SOURCE_DIR) + R"(/tests/data/networks/junction.toml"
end = 600
[sweep]
share = [0, 50]
equipped = ["acc", "cacc", "acc=1,cacc=1"]
platoons = ["off", "on"]
[replicates]
count = 2
[output]
trips = true
)";

std::string files_of(const fs::path& dir, const std::vector<std::string>& names) {
  std::string all;
  for (const std::string& f : names) all += slurp(dir / f) + "\x1f";
  return all;
}

// The sweep `text` on 1, 2 and 7 threads and on 2 MPI ranks: `names` are byte for byte the same.
void expect_byte_identical(const std::string& tag, const std::string& text, const std::vector<std::string>& names) {
  const fs::path file = scratch(tag) / (tag + ".toml");
  write_text(file, text);
  std::string reference;
  for (int threads : {1, 2, 7}) {
    const fs::path out = scratch(tag + "_t" + std::to_string(threads));
    const CmdResult r = run_cli("sweep " + file.string() + " --quiet --threads " + std::to_string(threads) + " --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string files = files_of(out, names);
    EXPECT_GT(files.size(), 1000u);
    if (reference.empty()) reference = files;
    EXPECT_EQ(files, reference) << threads << " threads";
  }
  if (std::string(PSIM_MPIEXEC).empty()) GTEST_SKIP() << "built without MPI: the 2-rank comparison is skipped";
  const fs::path out = scratch(tag + "_mpi");
  const CmdResult r = run_cli("sweep " + file.string() + " --quiet --out " + out.string(),
                              "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " + std::string(PSIM_MPIEXEC) +
                                  " -n 2 --oversubscribe ");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("on 2 rank(s)"), std::string::npos) << r.out;
  EXPECT_EQ(files_of(out, names), reference) << "mpirun -n 2";
}

TEST(SweepCli, ByteIdenticalForAnyThreadCountAndMpiRanks) {
  expect_byte_identical("det", kDeterminism, {"runs.csv", "summary.csv", "summary.json", "runs/000007.detector.csv"});
}

TEST(SweepCli, NetworkSweepByteIdenticalForAnyThreadCountAndMpiRanks) {
  expect_byte_identical("netdet", kNetworkSweep,
                        {"runs.csv", "summary.csv", "summary.json", "summary_metrics.csv", "runs/000003.trips.csv",
                         "runs/000021.trips.csv", "runs/000021.platoon_events.csv"});
}

// Kills the sweep `text` with SIGKILL once `kill_after` rows are written, tears its last row,
// resumes it, and compares with an uninterrupted run of `total` runs.
void expect_resume(const std::string& tag, const std::string& text, std::size_t kill_after, std::size_t total) {
  const fs::path file = scratch(tag) / (tag + ".toml");
  write_text(file, text);
  const fs::path whole = scratch(tag + "_whole");
  ASSERT_EQ(run_cli("sweep " + file.string() + " --quiet --threads 2 --out " + whole.string()).status, 0);

  // Start the same sweep, kill it with SIGKILL once some rows are written.
  const fs::path cut = scratch(tag + "_cut");
  const std::string bin = PSIM_BINARY;
  std::vector<std::string> args = {bin, "sweep", file.string(), "--quiet", "--threads", "1", "--out", cut.string()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, bin.c_str(), nullptr, nullptr, argv.data(), environ), 0);
  const fs::path partial = cut / ".partial" / "rank0.csv";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  std::size_t rows = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    const std::string text = slurp(partial);
    rows = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
    if (rows > kill_after) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep finished before it could be killed";
  EXPECT_FALSE(fs::exists(cut / "runs.csv"));
  EXPECT_GT(rows, kill_after);
  // A kill inside a write leaves a torn last row; make sure there is one. The resumed sweep
  // must not fuse the next row to it.
  {
    const std::string text = slurp(partial);
    const std::size_t first_row = text.find('\n') + 1;
    if (!text.empty() && text.back() == '\n') std::ofstream(partial, std::ios::app) << text.substr(first_row, 7);
  }

  // Without --resume the unfinished sweep is refused; with it, the rest is run.
  const CmdResult refused = run_cli("sweep " + file.string() + " --quiet --out " + cut.string());
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("--resume"), std::string::npos) << refused.err;
  const CmdResult resumed = run_cli("sweep " + file.string() + " --quiet --resume --threads 2 --out " + cut.string());
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_NE(resumed.out.find(std::to_string(total) + " runs"), std::string::npos) << resumed.out;
  EXPECT_EQ(resumed.out.find("(" + std::to_string(total) + " now"), std::string::npos)
      << "nothing was resumed: " << resumed.out;
  for (const char* f : {"runs.csv", "summary.csv", "summary.json", "summary_metrics.csv"})
    EXPECT_EQ(slurp(cut / f), slurp(whole / f)) << f;
  EXPECT_FALSE(fs::exists(cut / ".partial"));
}

TEST(SweepCli, KilledAndResumedEqualsUninterrupted) {
  expect_resume("kill", R"(
[experiment]
name = "resume"
kind = "discharge"
[base]
equipped = "cacc"
[sweep]
downstream = ["free", "red"]
penetration = [10, 50, 90]
[replicates]
count = 300
)",
                200, 1800);
}

TEST(SweepCli, NetworkSweepKilledAndResumedEqualsUninterrupted) {
  expect_resume("netkill", R"(
[experiment]
name = "network_resume"
kind = "network"
[base]
scenario = ")" + std::string(PSIM_SOURCE_DIR) + R"(/tests/data/networks/junction.toml"
equipped = "cacc"
[sweep]
share = [25, 75]
[replicates]
count = 100
)",
                40, 200);
}

TEST(SweepCli, BadSweepFilesWriteNothing) {
  const fs::path dir = scratch("bad");
  const std::string head = "[experiment]\nname = \"bad\"\nkind = \"discharge\"\n";
  write_text(dir / "axis.toml", head + "[sweep]\npenetraton = [10]\n");
  write_text(dir / "empty.toml", head + "[sweep]\npenetration = []\n");
  write_text(dir / "range.toml", head + "[sweep]\npenetration = [10, 140]\n");
  write_text(dir / "typo.toml", head + "[base]\ndurration = 60\n");
  const fs::path out = dir / "out";
  expect_bad_input("sweep " + (dir / "axis.toml").string() + " --out " + out.string(), "axis.toml:5:15: error: unknown axis 'penetraton'");
  expect_bad_input("sweep " + (dir / "empty.toml").string() + " --out " + out.string(), "empty.toml:5");
  expect_bad_input("sweep " + (dir / "range.toml").string() + " --out " + out.string(), "penetration = 140 is out of range");
  expect_bad_input("sweep " + (dir / "typo.toml").string() + " --out " + out.string(), "did you mean 'duration'");
  expect_bad_input("sweep " + (dir / "none.toml").string() + " --out " + out.string(), "cannot read the sweep file: No such file");
  EXPECT_FALSE(fs::exists(out));
}

// A new sweep into the folder of an earlier one replaces that sweep's per-run files; a file
// there that platoonsim did not write is never deleted: the sweep is refused and names it.
TEST(SweepCli, NeverDeletesAFileItDidNotWrite) {
  const fs::path dir = scratch("foreign");
  write_text(dir / "s.toml", "[experiment]\nname = \"s\"\nkind = \"discharge\"\n[base]\nduration = 10\n"
                             "vehicles = 10\n[sweep]\npenetration = [0, 50]\n[output]\ndetector = true\n");
  const fs::path out = dir / "out";
  ASSERT_EQ(run_cli("sweep " + (dir / "s.toml").string() + " --quiet --out " + out.string()).status, 0);
  EXPECT_TRUE(fs::exists(out / "runs" / "000001.detector.csv"));
  write_text(out / "runs" / "notes.txt", "mine");
  expect_bad_input("sweep " + (dir / "s.toml").string() + " --quiet --out " + out.string(),
                   "runs/notes.txt: error: was not written by platoonsim");
  EXPECT_EQ(slurp(out / "runs" / "notes.txt"), "mine");
  EXPECT_TRUE(fs::exists(out / "runs" / "000001.detector.csv"));

  fs::remove(out / "runs" / "notes.txt");
  write_text(out / "runs" / "000007.detector.csv", "an earlier sweep's run 7");
  ASSERT_EQ(run_cli("sweep " + (dir / "s.toml").string() + " --quiet --out " + out.string()).status, 0);
  EXPECT_FALSE(fs::exists(out / "runs" / "000007.detector.csv")) << "a file of the earlier sweep was kept";
  EXPECT_TRUE(fs::exists(out / "runs" / "000001.detector.csv"));
}

}  // namespace
