// Columns of fixed-width elements appended piece by piece to anonymous temporary files, then
// written as the arrays of an .npz (io/npz/npz.hpp): the memory a long record needs stays
// bounded. The files have no name (O_TMPFILE), so nothing is left behind, even after a kill.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "io/npz/npz.hpp"

namespace psim {

class SpilledColumns {
 public:
  struct Column {
    std::string name, dtype;  // dtype as NumPy writes it: "<f8", "<i4", ...
    std::size_t width;        // bytes per element
  };
  explicit SpilledColumns(std::vector<Column> columns,
                          const std::filesystem::path& dir = std::filesystem::temp_directory_path());
  ~SpilledColumns();
  SpilledColumns(const SpilledColumns&) = delete;
  SpilledColumns& operator=(const SpilledColumns&) = delete;

  // n more elements of column k. Throws std::runtime_error when the disk is full.
  void append(std::size_t k, const void* data, std::size_t n);
  // Each column as one array of w, in order.
  void write_to(NpzWriter& w) const;

 private:
  std::vector<Column> columns_;
  std::vector<int> fds_;
  std::vector<std::uint64_t> bytes_;
  std::vector<std::uint32_t> crc_;
};

}  // namespace psim
