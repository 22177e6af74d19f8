#include "io/npz/spilled_columns.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fmt/format.h>
#include <ostream>
#include <stdexcept>

namespace psim {

namespace {

// An open file with no name in `dir`: O_TMPFILE, or (where the file system has none) a file made
// by mkstemp and unlinked at once.
int anonymous_file(const std::filesystem::path& dir) {
  int fd = ::open(dir.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0600);
  if (fd >= 0) return fd;
  std::string name = (dir / "platoonsim-columns-XXXXXX").string();
  fd = ::mkstemp(name.data());
  if (fd < 0)
    throw std::runtime_error(fmt::format("cannot create a temporary file in {}: {}", dir.string(), std::strerror(errno)));
  ::unlink(name.c_str());
  return fd;
}

}  // namespace

SpilledColumns::SpilledColumns(std::vector<Column> columns, const std::filesystem::path& dir)
    : columns_(std::move(columns)), bytes_(columns_.size(), 0), crc_(columns_.size(), 0) {
  try {
    for (std::size_t k = 0; k < columns_.size(); ++k) fds_.push_back(anonymous_file(dir));
  } catch (...) {
    for (int fd : fds_) ::close(fd);
    throw;
  }
}

SpilledColumns::~SpilledColumns() {
  for (int fd : fds_) ::close(fd);
}

void SpilledColumns::append(std::size_t k, const void* data, std::size_t n) {
  const std::size_t bytes = n * columns_[k].width;
  const auto* p = static_cast<const char*>(data);
  for (std::size_t done = 0; done < bytes;) {
    const ssize_t w = ::write(fds_[k], p + done, bytes - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) throw std::runtime_error(fmt::format("cannot write the FCD columns: {}", std::strerror(errno)));
    done += static_cast<std::size_t>(w);
  }
  crc_[k] = npz_crc(crc_[k], data, bytes);
  bytes_[k] += bytes;
}

void SpilledColumns::write_to(NpzWriter& w) const {
  std::vector<char> buf(std::size_t{4} << 20);
  for (std::size_t k = 0; k < columns_.size(); ++k)
    w.add_stream(columns_[k].name, columns_[k].dtype, bytes_[k] / columns_[k].width, bytes_[k], crc_[k],
                 [&](std::ostream& os) {
                   for (std::uint64_t at = 0; at < bytes_[k];) {
                     const ssize_t r = ::pread(fds_[k], buf.data(), std::min<std::uint64_t>(buf.size(), bytes_[k] - at),
                                               static_cast<off_t>(at));
                     if (r < 0 && errno == EINTR) continue;
                     if (r <= 0)
                       throw std::runtime_error(fmt::format("cannot read the FCD columns back: {}", std::strerror(errno)));
                     os.write(buf.data(), r);
                     at += static_cast<std::uint64_t>(r);
                   }
                 });
}

}  // namespace psim
