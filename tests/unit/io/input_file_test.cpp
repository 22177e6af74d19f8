// Input files read whole: a large file lies in memory aligned to 2 MiB pages with every byte as
// on disk, a small one too, and the same refusals as for any input file.
#include "io/input_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "core/diag.hpp"

namespace psim {
namespace {

namespace fs = std::filesystem;

// One directory per test process, removed when the process ends (the large files are 7 MB).
fs::path fresh_dir() {
  struct Dir {
    fs::path path = fs::temp_directory_path() / ("psim_input_" + std::to_string(::getpid()));
    Dir() { fs::create_directories(path); }
    ~Dir() {
      std::error_code ignored;
      fs::remove_all(path, ignored);
    }
  };
  static const Dir dir;
  return dir.path;
}

fs::path write(const std::string& name, const std::string& bytes) {
  const fs::path p = fresh_dir() / name;
  std::ofstream(p, std::ios::binary) << bytes;
  return p;
}

// Lines of varying length, so that a misplaced byte would show.
std::string lines(std::size_t bytes) {
  std::string s;
  for (int k = 0; s.size() < bytes; ++k) s += "<v id=\"" + std::to_string(k) + std::string(k % 7, 'x') + "\"/>\n";
  return s;
}

std::string refusal(const fs::path& p) {
  try {
    read_input_text(p.string(), "XML file");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(InputText, ALargeFileIsReadWholeOnLargePageBoundaries) {
  const std::string text = lines(std::size_t{5} << 20);
  const InputText t = read_input_text(write("large.xml", text).string(), "XML file");
  ASSERT_EQ(t.size(), text.size());
  EXPECT_EQ(std::memcmp(t.data(), text.data(), text.size()), 0);
  EXPECT_EQ(t.data()[t.size()], '\0');
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(t.data()) % (std::uintptr_t{2} << 20), 0u);
}

TEST(InputText, SmallAndEmptyFilesAreReadWhole) {
  const std::string text = lines(300);
  const InputText t = read_input_text(write("small.xml", text).string(), "XML file");
  EXPECT_EQ(std::string(t.data(), t.size()), text);
  const InputText e = read_input_text(write("empty.xml", "").string(), "XML file");
  EXPECT_EQ(e.size(), 0u);
  EXPECT_EQ(e.data()[0], '\0');
}

TEST(InputText, MovingHandsTheBytesOver) {
  InputText a = read_input_text(write("moved.xml", "<a/>\n").string(), "XML file");
  const char* const bytes = a.data();
  InputText b = std::move(a);
  EXPECT_EQ(b.data(), bytes);
  EXPECT_EQ(std::string(b.data(), b.size()), "<a/>\n");
  InputText c;
  c = std::move(b);
  EXPECT_EQ(c.data(), bytes);
}

TEST(InputText, RefusesWhatIsNotAReadableTextFile) {
  // a NUL byte on line 3, column 5 of a large file
  std::string text = "<a>\n<b/>\n<c x=\"1\"/>\n" + lines(std::size_t{2} << 20);
  text[text.find("x=")] = '\0';
  const std::string nul = refusal(write("nul.xml", text));
  EXPECT_NE(nul.find("nul.xml:3:4: error: the file holds a NUL byte: the XML file must be text"), std::string::npos)
      << nul;
  EXPECT_NE(refusal(fresh_dir()).find("cannot read the XML file: it is a directory"), std::string::npos);
  EXPECT_NE(refusal(fresh_dir() / "missing.xml").find("cannot read the XML file: No such file"), std::string::npos);
  EXPECT_NE(refusal("/dev/zero").find("it is not a regular file"), std::string::npos);
}

}  // namespace
}  // namespace psim
