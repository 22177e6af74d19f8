// Reading an input file whole (scenario, sweep, class and SUMO files). Anything that is not a
// readable regular file of a sane size is an InputError that names the path and says what it
// is: a missing file, a directory, a device such as /dev/zero, an over-long name.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

namespace psim {

inline constexpr std::uintmax_t kMaxInputBytes = std::uintmax_t{4} << 30;  // 4 GiB

// The bytes of `path`; `what` names the file's role in messages ("scenario file").
std::string read_input_file(const std::string& path, const std::string& what);

// A file's bytes in writable memory of their own, for parsers that work in place. A file of a
// megabyte or more lies in memory that the kernel may back with 2 MiB pages, so that reading it
// costs a page fault per 2 MiB rather than per 4 KiB (docs/performance.md, "XML in 2 MiB pages").
class InputText {
 public:
  InputText() = default;
  InputText(const InputText&) = delete;
  InputText& operator=(const InputText&) = delete;
  InputText(InputText&& o) noexcept;
  InputText& operator=(InputText&& o) noexcept;
  ~InputText();

  char* data() { return data_; }
  const char* data() const { return data_; }
  std::size_t size() const { return size_; }
  // The bytes a text may hold here, its NUL after it included.
  std::size_t capacity() const { return capacity_; }

 private:
  friend InputText read_input_text(const std::string& path, const std::string& what, InputText spare,
                                   std::size_t capacity);
  void release();
  char* data_ = nullptr;  // the file's first byte; a NUL follows its last
  std::size_t size_ = 0;
  std::size_t capacity_ = 0;  // bytes at data_
};

// The same checks and messages as read_input_file. The text goes into the memory of `spare` (a
// text no longer needed) where that holds it: its pages are already the program's, and fresh
// memory costs the kernel's zeroing (docs/performance.md, "Fresh memory"). `capacity` bytes at
// least are set aside, for a later file to take this one's memory as its spare.
InputText read_input_text(const std::string& path, const std::string& what, InputText spare = {},
                          std::size_t capacity = 0);

}  // namespace psim
