// Input files read whole: a large file lies in memory aligned to 2 MiB pages with every byte as
// on disk, a small one too, a file read into the memory of one before it too, and the same
// refusals as for any input file.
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

// A text no longer needed lends its memory to the next file where that fits, with the new
// file's bytes and a NUL after them (whatever the old text held past them); where it does not
// fit, the next file gets memory of its own. A capacity sets room aside for a later file.
TEST(InputText, TheNextFileIsReadIntoASpareThatHoldsIt) {
  const std::string big = lines(std::size_t{3} << 20), small = lines(std::size_t{1} << 20);
  InputText first = read_input_text(write("first.xml", small).string(), "XML file", {}, big.size() + 1);
  EXPECT_GE(first.capacity(), big.size() + 1);
  const char* const memory = first.data();
  const InputText second = read_input_text(write("second.xml", big).string(), "XML file", std::move(first));
  EXPECT_EQ(second.data(), memory);
  ASSERT_EQ(second.size(), big.size());
  EXPECT_EQ(std::memcmp(second.data(), big.data(), big.size()), 0);
  EXPECT_EQ(second.data()[second.size()], '\0');

  InputText longer = read_input_text(write("longer.xml", big).string(), "XML file");
  const InputText shorter = read_input_text(write("shorter.xml", small).string(), "XML file", std::move(longer));
  EXPECT_EQ(std::string(shorter.data(), shorter.size()), small);
  EXPECT_EQ(shorter.data()[shorter.size()], '\0');

  InputText tight = read_input_text(write("tight.xml", small).string(), "XML file");
  const InputText grown = read_input_text(write("grown.xml", big).string(), "XML file", std::move(tight));
  ASSERT_EQ(grown.size(), big.size());
  EXPECT_EQ(std::memcmp(grown.data(), big.data(), big.size()), 0);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(grown.data()) % (std::uintptr_t{2} << 20), 0u);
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
