#include "io/input_file.hpp"

#include <fmt/format.h>
#include <sys/mman.h>
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <utility>

#include "core/diag.hpp"

namespace psim {

namespace {

InputError refusal(const std::string& path, const std::string& what, const std::string& why) {
  return InputError(Diagnostic{path, 0, 0, "cannot read the " + what + ": " + why, ""});
}

// The size of a readable regular file of at most kMaxInputBytes.
std::size_t checked_size(const std::string& path, const std::string& what) {
  if (path.empty()) throw InputError(Diagnostic{"", 0, 0, "an empty path was given for the " + what, ""});
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw refusal(path, what, std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw refusal(path, what, "it is a directory");
  if (!S_ISREG(st.st_mode)) throw refusal(path, what, "it is not a regular file (a device, a pipe or a socket)");
  const auto size = static_cast<std::uintmax_t>(st.st_size);
  if (size > kMaxInputBytes)
    throw refusal(path, what,
                  fmt::format("it holds {} bytes; an input file may hold at most {} bytes", size, kMaxInputBytes));
  return static_cast<std::size_t>(size);
}

// Reads the file's `size` bytes into `out`.
void read_whole(const std::string& path, const std::string& what, char* out, std::size_t size) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw refusal(path, what, std::strerror(errno));
  in.read(out, static_cast<std::streamsize>(size));
  if (static_cast<std::size_t>(in.gcount()) != size) throw refusal(path, what, "it could not be read whole");
}

// Text files only: a NUL byte is named where it is (parsers would stop there and blame the end).
void refuse_nul(const std::string& path, const std::string& what, const char* text, std::size_t size) {
  const auto* const nul = static_cast<const char*>(std::memchr(text, '\0', size));
  if (!nul) return;
  const char* line_start = nul;
  while (line_start != text && line_start[-1] != '\n') --line_start;
  const auto line = 1 + std::count(text, nul, '\n');
  throw InputError(Diagnostic{path, static_cast<int>(line), static_cast<int>(nul - line_start + 1),
                              "the file holds a NUL byte: the " + what + " must be text", ""});
}

constexpr std::size_t kLargePage = std::size_t{2} << 20;
constexpr std::size_t kLargeFile = std::size_t{1} << 20;  // files from here on get 2 MiB pages

}  // namespace

std::string read_input_file(const std::string& path, const std::string& what) {
  const std::size_t size = checked_size(path, what);
  std::string text(size, '\0');
  read_whole(path, what, text.data(), size);
  refuse_nul(path, what, text.data(), size);
  return text;
}

InputText::InputText(InputText&& o) noexcept
    : data_(std::exchange(o.data_, nullptr)),
      size_(std::exchange(o.size_, 0)),
      capacity_(std::exchange(o.capacity_, 0)) {}

InputText& InputText::operator=(InputText&& o) noexcept {
  if (this != &o) {
    release();
    data_ = std::exchange(o.data_, nullptr);
    size_ = std::exchange(o.size_, 0);
    capacity_ = std::exchange(o.capacity_, 0);
  }
  return *this;
}

InputText::~InputText() { release(); }

void InputText::release() {
  std::free(data_);
  data_ = nullptr;
  size_ = 0;
  capacity_ = 0;
}

InputText read_input_text(const std::string& path, const std::string& what, InputText spare, std::size_t capacity) {
  const std::size_t size = checked_size(path, what);
  InputText t;
  if (spare.data_ && spare.capacity_ >= size + 1) {
    t = std::move(spare);
  } else {
    spare.release();
    // From the program's allocator (freed, the memory goes back to it for what is built later,
    // not to the kernel), a large file's text aligned to a large page.
    const std::size_t bytes = std::max(size + 1, capacity);
    const std::size_t align = bytes >= kLargeFile ? kLargePage : alignof(std::max_align_t);
    const std::size_t used = (bytes + align - 1) / align * align;
    t.data_ = static_cast<char*>(std::aligned_alloc(align, used));
    if (!t.data_) throw refusal(path, what, fmt::format("no memory for its {} bytes", size));
    t.capacity_ = used;
    // Advice only: where the kernel has no large pages to give, small ones are used.
    if (align == kLargePage) ::madvise(t.data_, used, MADV_HUGEPAGE);
  }
  read_whole(path, what, t.data_, size);
  t.data_[size] = '\0';
  t.size_ = size;
  refuse_nul(path, what, t.data_, size);
  return t;
}

}  // namespace psim
