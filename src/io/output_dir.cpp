#include "io/output_dir.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>

#include "core/diag.hpp"

namespace psim {

namespace fs = std::filesystem;

namespace {

// The PID of ".NAME.tmp.PID", or 0 if the name is not one of our temporaries.
long temporary_pid(const std::string& name) {
  const std::size_t dot = name.rfind(".tmp.");
  if (name.empty() || name[0] != '.' || dot == std::string::npos || dot + 5 >= name.size()) return 0;
  const std::string digits = name.substr(dot + 5);
  if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9) return 0;
  return std::strtol(digits.c_str(), nullptr, 10);
}

bool process_gone(long pid) { return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH; }

}  // namespace

OutputDir::OutputDir(fs::path dir) : dir_(std::move(dir)) {
  std::error_code ec;
  created_ = fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_))
    throw InputError(Diagnostic{dir_.string(), 0, 0,
                                ec ? "cannot create output directory: " + ec.message()
                                   : "cannot create output directory: a file of that name exists",
                                ""});
  remove_stale_temporaries(dir_);
}

OutputDir::~OutputDir() {
  if (committed_) return;
  std::error_code ec;
  for (auto& f : files_) {
    f.stream.reset();
    fs::remove(f.tmp, ec);
  }
  if (created_ && fs::is_empty(dir_, ec)) fs::remove(dir_, ec);
}

std::ostream& OutputDir::open(const std::string& name) {
  File f;
  f.name = name;
  f.tmp = dir_ / ("." + name + ".tmp." + std::to_string(::getpid()));
  f.stream = std::make_unique<std::ofstream>(f.tmp, std::ios::binary | std::ios::trunc);
  if (!*f.stream) throw InputError(Diagnostic{(dir_ / name).string(), 0, 0, "cannot write file", ""});
  files_.push_back(std::move(f));
  return *files_.back().stream;
}

void OutputDir::write(const std::string& name, const std::string& content) { open(name) << content; }

void OutputDir::commit() {
  for (auto& f : files_) {
    f.stream->flush();
    if (!*f.stream) throw std::runtime_error("error writing " + (dir_ / f.name).string());
    f.stream.reset();
  }
  for (auto& f : files_) fs::rename(f.tmp, dir_ / f.name);
  committed_ = true;
}

void remove_stale_temporaries(const fs::path& dir) {
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const long pid = temporary_pid(it->path().filename().string());
    std::error_code rm;
    if (pid > 0 && process_gone(pid) && it->is_regular_file(rm)) fs::remove(it->path(), rm);
  }
}

void clear_own_files(const fs::path& dir, const std::function<bool(const std::string&)>& ours,
                     const std::string& what) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return;
  if (!fs::is_directory(dir, ec))
    throw InputError(Diagnostic{dir.string(), 0, 0, "is not a directory; platoonsim writes " + what + " there", ""});
  std::vector<fs::path> own;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (!e.is_regular_file() || !(ours(name) || temporary_pid(name) > 0))
      throw InputError(Diagnostic{e.path().string(), 0, 0,
                                  "was not written by platoonsim, which keeps " + what + " in " + dir.string() +
                                      " and replaces them on a new run; move it away or choose another --out",
                                  ""});
    own.push_back(e.path());
  }
  for (const auto& p : own) fs::remove(p);
}

}  // namespace psim
