#include "io/output_dir.hpp"

#include <unistd.h>

#include "core/diag.hpp"

namespace psim {

namespace fs = std::filesystem;

OutputDir::OutputDir(fs::path dir) : dir_(std::move(dir)) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_))
    throw InputError(Diagnostic{dir_.string(), 0, 0, "cannot create output directory: " + ec.message(), ""});
}

OutputDir::~OutputDir() {
  if (committed_) return;
  for (auto& f : files_) {
    f.stream.reset();
    std::error_code ec;
    fs::remove(f.tmp, ec);
  }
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

}  // namespace psim
