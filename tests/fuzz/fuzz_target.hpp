// Shared by the fuzz targets (docs/reliability.md, "Fuzzing"): what counts as a finding, and a
// private folder for inputs that the readers take as files.
//
// A target feeds one input to one reader (and what it builds). Bad input must end in an
// InputError, a broken run in an InvariantViolation; anything else that escapes (another
// exception, a crash, a sanitizer report, a hang) is a finding.
#pragma once
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/diag.hpp"

namespace psim::fuzz {

// Runs f; the two expected outcomes of bad input return normally.
template <class F>
void expect_clean(F&& f) {
  try {
    f();
  } catch (const InputError&) {
  } catch (const InvariantViolation&) {
  }
}

inline std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// This process's scratch folder (created once), with a copy of the tiny SUMO scenario of
// tests/data/sumo for targets that need a network or configuration beside their input.
inline const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    namespace fs = std::filesystem;
    const fs::path d = fs::temp_directory_path() / ("psim_fuzz_" + std::to_string(::getpid()));
    fs::create_directories(d);
    for (const char* f : {"tiny.net.xml", "tiny.rou.xml"})
      fs::copy_file(fs::path(PSIM_SOURCE_DIR) / "tests/data/sumo" / f, d / f, fs::copy_options::overwrite_existing);
    return d;
  }();
  return dir;
}

// Writes the input to scratch()/name and returns the path.
inline std::string write_input(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path p = scratch() / name;
  std::ofstream(p, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                             static_cast<std::streamsize>(size));
  return p.string();
}

}  // namespace psim::fuzz
