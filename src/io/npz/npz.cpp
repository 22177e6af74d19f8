#include "io/npz/npz.hpp"

#include <zlib.h>

#include <algorithm>
#include <fmt/format.h>
#include <fstream>
#include <limits>

#include "core/diag.hpp"

namespace psim {

namespace {

constexpr std::uint32_t k32 = 0xFFFFFFFFu;

void put16(std::string& s, std::uint16_t v) {
  s += static_cast<char>(v & 0xFF);
  s += static_cast<char>(v >> 8);
}
void put32(std::string& s, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) s += static_cast<char>((v >> (8 * k)) & 0xFF);
}
void put64(std::string& s, std::uint64_t v) {
  for (int k = 0; k < 8; ++k) s += static_cast<char>((v >> (8 * k)) & 0xFF);
}
std::uint64_t get(const std::string& s, std::size_t at, int bytes) {
  std::uint64_t v = 0;
  for (int k = bytes - 1; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(s[at + static_cast<std::size_t>(k)]);
  return v;
}

// NumPy's format 1.0 header for a 1-D array, padded so that the data starts at a multiple of 64.
std::string npy_header(const std::string& dtype, std::size_t n) {
  std::string dict = fmt::format("{{'descr': '{}', 'fortran_order': False, 'shape': ({},), }}", dtype, n);
  const std::size_t total = 10 + dict.size() + 1;
  dict.append((64 - total % 64) % 64, ' ');
  dict += '\n';
  std::string h = "\x93NUMPY";
  h += '\x01';
  h += '\x00';
  put16(h, static_cast<std::uint16_t>(dict.size()));
  return h + dict;
}

// UTF-8 to code points (a byte that is not valid UTF-8 stands for itself).
std::vector<std::uint32_t> code_points(const std::string& s) {
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    const int extra = c >= 0xF0 ? 3 : c >= 0xE0 ? 2 : c >= 0xC0 ? 1 : 0;
    if (extra == 0 || i + static_cast<std::size_t>(extra) >= s.size()) {
      out.push_back(c);
      ++i;
      continue;
    }
    std::uint32_t cp = c & (0x3F >> extra);
    for (int k = 1; k <= extra; ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]) & 0x3F);
    out.push_back(cp);
    i += static_cast<std::size_t>(extra) + 1;
  }
  return out;
}

void append_utf8(std::string& out, std::uint32_t cp) {
  if (cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) cp = 0xFFFD;  // not a character: the replacement one
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

}  // namespace

void NpzWriter::add_raw(const std::string& name, const std::string& dtype, const void* data, std::size_t n,
                        std::size_t width) {
  add_member(name, npy_header(dtype, n), data, n * width);
}

void NpzWriter::add(const std::string& name, const std::vector<std::string>& v) {
  std::vector<std::vector<std::uint32_t>> cps;
  std::size_t width = 1;
  for (const std::string& s : v) {
    cps.push_back(code_points(s));
    width = std::max(width, cps.back().size());
  }
  std::string data;
  data.reserve(v.size() * width * 4);
  for (const auto& c : cps)
    for (std::size_t k = 0; k < width; ++k) put32(data, k < c.size() ? c[k] : 0);
  add_member(name, npy_header(fmt::format("<U{}", width), v.size()), data.data(), data.size());
}

std::uint32_t npz_crc(std::uint32_t crc, const void* data, std::size_t bytes) {
  const auto* p = static_cast<const Bytef*>(data);
  uLong c = crc;
  for (std::size_t done = 0; done < bytes;) {
    const auto chunk = static_cast<uInt>(std::min<std::size_t>(bytes - done, 1u << 30));
    c = crc32(c, p + done, chunk);
    done += chunk;
  }
  return static_cast<std::uint32_t>(c);
}

void NpzWriter::add_member(const std::string& name, const std::string& header, const void* data, std::size_t bytes) {
  begin_member(name, header, bytes, npz_crc(0, data, bytes));
  os_.write(static_cast<const char*>(data), static_cast<std::streamsize>(bytes));
  pos_ += bytes;
}

void NpzWriter::add_stream(const std::string& name, const std::string& dtype, std::size_t n, std::uint64_t bytes,
                           std::uint32_t crc, const std::function<void(std::ostream&)>& copy) {
  begin_member(name, npy_header(dtype, n), bytes, crc);
  copy(os_);
  pos_ += bytes;
}

void NpzWriter::begin_member(const std::string& name, const std::string& header, std::uint64_t bytes,
                             std::uint32_t data_crc) {
  const std::string file = name + ".npy";
  const std::uint64_t size = header.size() + bytes;
  const auto crc = static_cast<std::uint32_t>(
      crc32_combine(npz_crc(0, header.data(), header.size()), data_crc, static_cast<z_off_t>(bytes)));
  const bool big = size >= k32;
  std::string h;
  put32(h, 0x04034b50);
  put16(h, big ? 45 : 20);
  put16(h, 0);       // flags
  put16(h, 0);       // stored
  put16(h, 0);       // time 00:00
  put16(h, 0x0021);  // 1980-01-01: the same bytes for the same run
  put32(h, crc);
  put32(h, big ? k32 : static_cast<std::uint32_t>(size));
  put32(h, big ? k32 : static_cast<std::uint32_t>(size));
  put16(h, static_cast<std::uint16_t>(file.size()));
  put16(h, big ? 20 : 0);
  h += file;
  if (big) {
    put16(h, 0x0001);
    put16(h, 16);
    put64(h, size);
    put64(h, size);
  }
  entries_.push_back({file, pos_, size, crc});
  os_.write(h.data(), static_cast<std::streamsize>(h.size()));
  os_.write(header.data(), static_cast<std::streamsize>(header.size()));
  pos_ += h.size() + header.size();
}

void NpzWriter::finish() {
  if (finished_) return;
  finished_ = true;
  const std::uint64_t cd_start = pos_;
  std::string cd;
  for (const Entry& e : entries_) {
    const bool big_size = e.size >= k32, big_off = e.offset >= k32;
    std::string extra;
    if (big_size) {
      put64(extra, e.size);
      put64(extra, e.size);
    }
    if (big_off) put64(extra, e.offset);
    put32(cd, 0x02014b50);
    put16(cd, 45);
    put16(cd, (big_size || big_off) ? 45 : 20);
    put16(cd, 0);
    put16(cd, 0);
    put16(cd, 0);
    put16(cd, 0x0021);
    put32(cd, e.crc);
    put32(cd, big_size ? k32 : static_cast<std::uint32_t>(e.size));
    put32(cd, big_size ? k32 : static_cast<std::uint32_t>(e.size));
    put16(cd, static_cast<std::uint16_t>(e.name.size()));
    put16(cd, static_cast<std::uint16_t>(extra.empty() ? 0 : extra.size() + 4));
    put16(cd, 0);  // comment
    put16(cd, 0);  // disk
    put16(cd, 0);  // internal attributes
    put32(cd, 0);  // external attributes
    put32(cd, big_off ? k32 : static_cast<std::uint32_t>(e.offset));
    cd += e.name;
    if (!extra.empty()) {
      put16(cd, 0x0001);
      put16(cd, static_cast<std::uint16_t>(extra.size()));
      cd += extra;
    }
  }
  const std::uint64_t cd_size = cd.size(), count = entries_.size();
  const bool zip64 = cd_start >= k32 || cd_size >= k32 || count >= 0xFFFF;
  if (zip64) {
    const std::uint64_t at = cd_start + cd_size;
    put32(cd, 0x06064b50);
    put64(cd, 44);
    put16(cd, 45);
    put16(cd, 45);
    put32(cd, 0);
    put32(cd, 0);
    put64(cd, count);
    put64(cd, count);
    put64(cd, cd_size);
    put64(cd, cd_start);
    put32(cd, 0x07064b50);
    put32(cd, 0);
    put64(cd, at);
    put32(cd, 1);
  }
  put32(cd, 0x06054b50);
  put16(cd, 0);
  put16(cd, 0);
  put16(cd, zip64 ? 0xFFFF : static_cast<std::uint16_t>(count));
  put16(cd, zip64 ? 0xFFFF : static_cast<std::uint16_t>(count));
  put32(cd, zip64 ? k32 : static_cast<std::uint32_t>(cd_size));
  put32(cd, zip64 ? k32 : static_cast<std::uint32_t>(cd_start));
  put16(cd, 0);
  os_.write(cd.data(), static_cast<std::streamsize>(cd.size()));
  pos_ += cd.size();
}

namespace {

// The value of 'key' in a .npy header dict, as written ("'<f8'", "False", "(12,)").
std::string dict_value(const std::string& dict, const std::string& key) {
  const std::size_t k = dict.find("'" + key + "'");
  if (k == std::string::npos) return "";
  std::size_t v = dict.find(':', k);
  if (v == std::string::npos) return "";
  ++v;
  while (v < dict.size() && dict[v] == ' ') ++v;
  std::size_t end = v;
  if (v < dict.size() && dict[v] == '(') end = dict.find(')', v) + 1;
  else if (v < dict.size() && dict[v] == '\'') end = dict.find('\'', v + 1) + 1;
  else end = dict.find_first_of(",}", v);
  return end == std::string::npos || end == 0 ? "" : dict.substr(v, end - v);
}

// Text from the file for a message: bytes outside printable ASCII as \xNN, at most 200.
std::string printable(const std::string& s) {
  std::string out;
  for (std::size_t k = 0; k < s.size() && k < 200; ++k) {
    const auto c = static_cast<unsigned char>(s[k]);
    if (c >= 0x20 && c < 0x7F) out += static_cast<char>(c);
    else out += fmt::format("\\x{:02x}", c);
  }
  return s.size() > 200 ? out + "..." : out;
}

}  // namespace

std::map<std::string, NpyArray> read_npz(const std::filesystem::path& path) {
  auto fail = [&](const std::string& what) { throw InputError(Diagnostic{path.string(), 0, 0, what, ""}); };
  std::ifstream in(path, std::ios::binary);
  if (!in) fail("cannot read file");
  const std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // the end of central directory record, then (ZIP64) its locator and record
  std::size_t eocd = std::string::npos;
  for (std::size_t k = s.size() >= 22 ? s.size() - 22 : 0; s.size() >= 22; --k) {
    if (get(s, k, 4) == 0x06054b50) {
      eocd = k;
      break;
    }
    if (k == 0 || s.size() - k > 22 + 65535) break;
  }
  if (eocd == std::string::npos) fail("is not an .npz file (no ZIP directory)");
  std::uint64_t count = get(s, eocd + 10, 2), cd_off = get(s, eocd + 16, 4);
  if ((count == 0xFFFF || cd_off == k32) && eocd >= 20 && get(s, eocd - 20, 4) == 0x07064b50) {
    const std::uint64_t z = get(s, eocd - 12, 8);
    if (z > s.size() || s.size() - z < 56 || get(s, z, 4) != 0x06064b50) fail("has a broken ZIP64 directory");
    count = get(s, z + 32, 8);
    cd_off = get(s, z + 48, 8);
  }
  std::map<std::string, NpyArray> out;
  std::uint64_t at = cd_off;
  for (std::uint64_t e = 0; e < count; ++e) {
    if (at > s.size() || s.size() - at < 46 || get(s, at, 4) != 0x02014b50) fail("has a broken ZIP directory");
    const auto method = get(s, at + 10, 2);
    std::uint64_t size = get(s, at + 24, 4), offset = get(s, at + 42, 4);
    const auto name_len = get(s, at + 28, 2), extra_len = get(s, at + 30, 2), comment_len = get(s, at + 32, 2);
    if (at + 46 + name_len + extra_len + comment_len > s.size()) fail("has a broken ZIP directory");
    const std::string name = printable(s.substr(at + 46, name_len));
    const std::uint64_t extra_end = at + 46 + name_len + extra_len;
    for (std::uint64_t x = at + 46 + name_len; x + 4 <= extra_end;) {
      const auto id = get(s, x, 2), len = get(s, x + 2, 2);
      if (x + 4 + len > extra_end) fail("has a broken ZIP directory");
      std::uint64_t f = x + 4;
      if (id == 0x0001) {
        if (size == k32 && f + 16 <= x + 4 + len) {
          size = get(s, f + 8, 8);
          f += 16;
        }
        if (offset == k32 && f + 8 <= x + 4 + len) offset = get(s, f, 8);
      }
      x += 4 + len;
    }
    at += 46 + name_len + extra_len + comment_len;
    if (method != 0) fail(fmt::format("member '{}' is compressed; platoonsim reads the uncompressed .npz it writes", name));
    if (offset > s.size() || s.size() - offset < 30) fail("has a broken ZIP entry");
    const std::uint64_t data = offset + 30 + get(s, offset + 26, 2) + get(s, offset + 28, 2);
    if (data > s.size() || size > s.size() - data || size < 12 || s.compare(data, 6, "\x93NUMPY") != 0)
      fail(fmt::format("member '{}' is not a .npy array", name));
    const int version = static_cast<unsigned char>(s[data + 6]);
    const std::uint64_t hlen = version == 1 ? get(s, data + 8, 2) : get(s, data + 8, 4);
    const std::uint64_t body = data + (version == 1 ? 10 : 12) + hlen;
    if (body > data + size) fail(fmt::format("member '{}' has a header longer than itself", name));
    const std::string dict = s.substr(data + (version == 1 ? 10 : 12), hlen);
    NpyArray a;
    a.dtype = dict_value(dict, "descr");
    if (a.dtype.size() >= 2) a.dtype = a.dtype.substr(1, a.dtype.size() - 2);
    const std::string shape = dict_value(dict, "shape");
    if (dict_value(dict, "fortran_order") != "False" || shape.size() < 3 || shape.find(',') == std::string::npos ||
        shape.find(',') + 2 != shape.size() || a.dtype.empty() || a.dtype[0] == '>')
      fail(fmt::format("member '{}': platoonsim reads one-dimensional little-endian arrays (it has {})", name,
                       printable(dict)));
    auto number = [&](const std::string& text) -> std::size_t {
      if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || text.size() > 15)
        fail(fmt::format("member '{}' has a bad header: {}", name, printable(dict)));
      return std::stoull(text);
    };
    a.size = number(shape.substr(1, shape.find(',') - 1));
    a.bytes = s.substr(body, data + size - body);
    if (a.dtype.rfind("<U", 0) == 0) {
      const std::size_t w = number(a.dtype.substr(2));
      if (w == 0 || a.bytes.size() / 4 / w < a.size) fail(fmt::format("member '{}' is shorter than its shape", name));
      for (std::size_t k = 0; k < a.size; ++k) {
        std::string u;
        for (std::size_t c = 0; c < w; ++c) {
          const auto cp = static_cast<std::uint32_t>(get(a.bytes, (k * w + c) * 4, 4));
          if (cp == 0) break;
          append_utf8(u, cp);
        }
        a.strings.push_back(std::move(u));
      }
    }
    std::string key = name.size() > 4 && name.ends_with(".npy") ? name.substr(0, name.size() - 4) : name;
    out[key] = std::move(a);
  }
  return out;
}

}  // namespace psim
