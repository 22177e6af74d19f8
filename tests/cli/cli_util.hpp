// Helpers for tests that run the platoonsim binary.
#pragma once
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace psim::test {

namespace fs = std::filesystem;

struct CmdResult {
  int status;
  std::string out, err;
};

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// This process's temp folder, removed when the test program ends (set PSIM_KEEP_SCRATCH to keep it).
struct ScratchRoot {
  fs::path path = fs::temp_directory_path() / ("psim_test_" + std::to_string(::getpid()));
  ~ScratchRoot() {
    std::error_code ec;
    if (!std::getenv("PSIM_KEEP_SCRATCH")) fs::remove_all(path, ec);
  }
};
inline const ScratchRoot scratch_root;

// A fresh, empty scratch path (not created) under this process's temp folder.
inline fs::path scratch(const std::string& name) {
  const fs::path d = scratch_root.path / name;
  fs::remove_all(d);
  fs::create_directories(d.parent_path());
  return d;
}

// Runs `prefix platoonsim args`, capturing stdout, stderr and the exit status.
inline CmdResult run_cli(const std::string& args, const std::string& prefix = "") {
  static int counter = 0;
  const fs::path base = scratch("cmd" + std::to_string(counter++));
  const std::string cmd = prefix + std::string(PSIM_BINARY) + " " + args + " > " + base.string() + ".out 2> " +
                          base.string() + ".err < /dev/null";
  const int rc = std::system(cmd.c_str());
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, slurp(base.string() + ".out"), slurp(base.string() + ".err")};
}

inline void write_text(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

// The fields of a CSV line without quoted commas.
inline std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> f(1);
  for (char c : line) {
    if (c == ',') f.emplace_back();
    else f.back().push_back(c);
  }
  return f;
}

// Bad input: exit status 2, the message on stderr, nothing on stdout.
inline void expect_bad_input(const std::string& args, const std::string& message) {
  const CmdResult r = run_cli(args);
  EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << args << "\nstderr: " << r.err;
  EXPECT_TRUE(r.out.empty()) << args << "\nstdout: " << r.out;
}

}  // namespace psim::test
