// OutputDir's promises (docs/reliability.md): files appear at commit() or not at all, a failed
// run leaves no directory it created, and temporaries of killed processes are cleaned up.
#include "io/output_dir.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

#include "core/diag.hpp"

namespace psim {
namespace {

namespace fs = std::filesystem;

fs::path fresh(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("psim_outdir_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d.parent_path());
  return d;
}

// The PID of a process that has exited and been reaped.
pid_t dead_pid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return pid;
}

TEST(OutputDir, FilesAppearAtCommit) {
  const fs::path d = fresh("commit");
  OutputDir out(d);
  out.write("a.csv", "1\n");
  EXPECT_FALSE(fs::exists(d / "a.csv"));
  out.commit();
  std::ifstream in(d / "a.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "1");
}

TEST(OutputDir, AFailedRunLeavesNoDirectoryItCreated) {
  const fs::path d = fresh("failed");
  {
    OutputDir out(d);
    out.write("a.csv", "1\n");
  }
  EXPECT_FALSE(fs::exists(d));
}

TEST(OutputDir, AFailedRunKeepsADirectoryThatWasThere) {
  const fs::path d = fresh("kept");
  fs::create_directories(d);
  {
    OutputDir out(d);
    out.write("a.csv", "1\n");
  }
  EXPECT_TRUE(fs::is_directory(d));
  EXPECT_TRUE(fs::is_empty(d));
}

TEST(OutputDir, RemovesTemporariesOfKilledProcessesOnly) {
  const fs::path d = fresh("stale");
  fs::create_directories(d);
  const std::string dead = ".fcd.xml.tmp." + std::to_string(dead_pid());
  const std::string alive = ".fcd.xml.tmp." + std::to_string(::getppid());
  for (const std::string& n : {dead, alive, std::string(".notes.tmp.x"), std::string("user.txt")})
    std::ofstream(d / n) << "x";
  OutputDir out(d);
  EXPECT_FALSE(fs::exists(d / dead));
  EXPECT_TRUE(fs::exists(d / alive));
  EXPECT_TRUE(fs::exists(d / ".notes.tmp.x"));
  EXPECT_TRUE(fs::exists(d / "user.txt"));
}

TEST(OutputDir, AFileInPlaceOfTheDirectoryIsBadInput) {
  const fs::path d = fresh("file");
  std::ofstream(d) << "x";
  EXPECT_THROW(OutputDir out(d), InputError);
}

TEST(ClearOwnFiles, RemovesOursAndRefusesAForeignFile) {
  const fs::path d = fresh("clear");
  fs::create_directories(d);
  std::ofstream(d / "000001.trips.csv") << "x";
  std::ofstream(d / "mine.txt") << "x";
  const auto ours = [](const std::string& n) { return n.rfind("0000", 0) == 0; };
  EXPECT_THROW(clear_own_files(d, ours, "runs"), InputError);
  EXPECT_TRUE(fs::exists(d / "000001.trips.csv"));
  EXPECT_TRUE(fs::exists(d / "mine.txt"));
  fs::remove(d / "mine.txt");
  clear_own_files(d, ours, "runs");
  EXPECT_TRUE(fs::is_empty(d));
}

}  // namespace
}  // namespace psim
