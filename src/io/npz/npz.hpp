// NumPy's .npz files (a ZIP archive of .npy arrays, stored uncompressed), so that a run's columns
// load in one line: numpy.load("fcd.npz") (docs/outputs.md, "FCD"). One-dimensional arrays of
// little-endian numbers and of fixed-width strings (dtype <U). ZIP64 records are written when an
// array or the archive passes 4 GiB. The reader reads such files (those platoonsim writes).
#pragma once
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace psim {

class NpzWriter {
 public:
  explicit NpzWriter(std::ostream& os) : os_(os) {}
  void add(const std::string& name, const std::vector<double>& v) { add_raw(name, "<f8", v.data(), v.size(), 8); }
  void add(const std::string& name, const std::vector<float>& v) { add_raw(name, "<f4", v.data(), v.size(), 4); }
  void add(const std::string& name, const std::vector<std::int32_t>& v) { add_raw(name, "<i4", v.data(), v.size(), 4); }
  void add(const std::string& name, const std::vector<std::int8_t>& v) { add_raw(name, "|i1", v.data(), v.size(), 1); }
  void add(const std::string& name, const std::vector<std::string>& v);  // UTF-8 in, <U (UTF-32) out
  // An array of n elements of `dtype`, `bytes` long with CRC-32 `crc` (npz_crc), whose bytes
  // `copy` writes to the stream it is given.
  void add_stream(const std::string& name, const std::string& dtype, std::size_t n, std::uint64_t bytes,
                  std::uint32_t crc, const std::function<void(std::ostream&)>& copy);
  void finish();  // the central directory; once, after the last array

 private:
  struct Entry {
    std::string name;
    std::uint64_t offset, size;
    std::uint32_t crc;
  };
  void add_raw(const std::string& name, const std::string& dtype, const void* data, std::size_t n, std::size_t width);
  void add_member(const std::string& name, const std::string& header, const void* data, std::size_t bytes);
  void begin_member(const std::string& name, const std::string& header, std::uint64_t bytes, std::uint32_t data_crc);
  std::ostream& os_;
  std::uint64_t pos_ = 0;
  std::vector<Entry> entries_;
  bool finished_ = false;
};

// The CRC-32 of ZIP, continued over `bytes` more bytes (start with 0).
std::uint32_t npz_crc(std::uint32_t crc, const void* data, std::size_t bytes);

// One array read back: its dtype as NumPy writes it ("<f8", "<f4", "<i4", "|i1", "<U12"), its
// length, and its bytes (strings: decoded to UTF-8 in `strings`).
struct NpyArray {
  std::string dtype;
  std::size_t size = 0;
  std::string bytes;
  std::vector<std::string> strings;
};

// The arrays of an .npz file by name (without ".npy"). InputError naming the file and the
// problem for anything else: a compressed member, a multi-dimensional or big-endian array.
std::map<std::string, NpyArray> read_npz(const std::filesystem::path& path);

}  // namespace psim
