#include "io/input_file.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fmt/format.h>
#include <fstream>

#include "core/diag.hpp"

namespace psim {

std::string read_input_file(const std::string& path, const std::string& what) {
  auto refuse = [&](const std::string& why) { return InputError(Diagnostic{path, 0, 0, "cannot read the " + what + ": " + why, ""}); };
  if (path.empty()) throw InputError(Diagnostic{"", 0, 0, "an empty path was given for the " + what, ""});
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw refuse(std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw refuse("it is a directory");
  if (!S_ISREG(st.st_mode)) throw refuse("it is not a regular file (a device, a pipe or a socket)");
  const auto size = static_cast<std::uintmax_t>(st.st_size);
  if (size > kMaxInputBytes)
    throw refuse(fmt::format("it holds {} bytes; an input file may hold at most {} bytes", size, kMaxInputBytes));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw refuse(std::strerror(errno));
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  if (static_cast<std::uintmax_t>(in.gcount()) != size) throw refuse("it could not be read whole");
  // text files only: a NUL byte is named where it is (parsers would stop there and blame the end)
  if (const std::size_t nul = text.find('\0'); nul != std::string::npos) {
    const std::size_t line_start = text.rfind('\n', nul) == std::string::npos ? 0 : text.rfind('\n', nul) + 1;
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(nul), '\n');
    throw InputError(Diagnostic{path, static_cast<int>(line), static_cast<int>(nul - line_start + 1),
                                "the file holds a NUL byte: the " + what + " must be text", ""});
  }
  return text;
}

}  // namespace psim
