#include "io/input_file.hpp"

#include <sys/stat.h>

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
  return text;
}

}  // namespace psim
