// Reading an input file whole (scenario, sweep, class and SUMO files). Anything that is not a
// readable regular file of a sane size is an InputError that names the path and says what it
// is: a missing file, a directory, a device such as /dev/zero, an over-long name.
#pragma once
#include <cstdint>
#include <string>

namespace psim {

inline constexpr std::uintmax_t kMaxInputBytes = std::uintmax_t{4} << 30;  // 4 GiB

// The bytes of `path`; `what` names the file's role in messages ("scenario file").
std::string read_input_file(const std::string& path, const std::string& what);

}  // namespace psim
