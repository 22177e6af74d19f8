#include "io/output_dir.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <set>

#include <fmt/format.h>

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

// DIR/name written under a temporary name and renamed into place.
void write_atomically(const fs::path& dir, const std::string& name, const std::string& content) {
  const fs::path tmp = dir / ("." + name + ".tmp." + std::to_string(::getpid()));
  {
    std::ofstream os(tmp, std::ios::binary | std::ios::trunc);
    os << content;
    os.flush();
    if (!os) throw std::runtime_error("error writing " + (dir / name).string());
  }
  fs::rename(tmp, dir / name);
}

std::string manifest_text(const std::vector<std::string>& files, const ManifestOptions& m, const std::string& status) {
  const nlohmann::json j = {{"written_by", "platoonsim"}, {"command", m.command}, {"status", status}, {"files", files}};
  return j.dump(2) + "\n";
}

// The entries of `dir` that platoonsim did not write: not in the earlier manifest, not the
// manifest, not a temporary of ours.
std::vector<std::string> other_files(const fs::path& dir, const std::vector<std::string>& earlier) {
  const std::set<std::string> ours(earlier.begin(), earlier.end());
  std::vector<std::string> out;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    std::error_code st;
    const bool plain = it->is_regular_file(st);
    if (name == kManifestName || temporary_pid(name) > 0 || (plain && ours.count(name))) continue;
    out.push_back(plain ? name : name + "/");
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

OutputDir::OutputDir(fs::path dir, ManifestOptions manifest) : dir_(std::move(dir)), manifest_(std::move(manifest)) {
  std::error_code ec;
  created_ = fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_))
    throw InputError(Diagnostic{dir_.string(), 0, 0,
                                ec ? "cannot create output directory: " + ec.message()
                                   : "cannot create output directory: a file of that name exists",
                                ""});
  remove_stale_temporaries(dir_);
  if (!manifest_.enabled) return;
  earlier_ = read_manifest(dir_);
  if (manifest_.add_to_earlier && !earlier_.command.empty())
    manifest_.command = earlier_.command;  // the run's own, not the command that adds to it
  std::vector<std::string> others = other_files(dir_, earlier_.files);
  if (manifest_.allow_other_files) {
    // kept, unless the run would replace one of them
    std::erase_if(others, [&](const std::string& n) {
      return std::find(manifest_.may_write.begin(), manifest_.may_write.end(), n) == manifest_.may_write.end();
    });
    if (others.empty()) return;
    throw InputError(Diagnostic{dir_.string(), 0, 0,
                                fmt::format("{} holds {}, which platoonsim did not write and this run would replace; "
                                            "move it away or choose another folder (docs/outputs.md)",
                                            manifest_.option, others.front()),
                                ""});
  }
  if (others.empty()) return;
  std::string list;
  for (std::size_t k = 0; k < others.size() && k < 5; ++k) list += (k ? ", " : "") + others[k];
  if (others.size() > 5) list += fmt::format(" and {} more", others.size() - 5);
  throw InputError(Diagnostic{
      dir_.string(), 0, 0,
      fmt::format("{} holds files that platoonsim did not write ({}); platoonsim replaces the files of its earlier "
                  "run in a folder and never deletes others: choose an empty folder, or add --keep-other-files to "
                  "write beside them (docs/outputs.md)",
                  manifest_.option, list),
      ""});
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

void OutputDir::commit(const std::string& commit_status) {
  // files added to an earlier run's set keep that run's status
  const bool added = manifest_.add_to_earlier && !earlier_.status.empty();
  const std::string& status = added ? earlier_.status : commit_status;
  for (auto& f : files_) {
    f.stream->flush();
    if (!*f.stream) throw std::runtime_error("error writing " + (dir_ / f.name).string());
    f.stream.reset();
  }
  std::vector<std::string> names;
  for (const auto& f : files_) names.push_back(f.name);
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  // At every moment the manifest lists every file of ours in the folder: first the earlier set
  // and the new one together, then (the new files in place, the earlier ones removed) the new.
  std::vector<std::string> stale;
  if (manifest_.enabled && manifest_.add_to_earlier) {
    names.insert(names.end(), earlier_.files.begin(), earlier_.files.end());
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
  }
  if (manifest_.enabled) {
    for (const std::string& e : earlier_.files)
      if (!std::binary_search(names.begin(), names.end(), e)) stale.push_back(e);
    std::vector<std::string> both = names;
    both.insert(both.end(), stale.begin(), stale.end());
    std::sort(both.begin(), both.end());
    write_atomically(dir_, kManifestName, manifest_text(both, manifest_, status));
  }
  for (auto& f : files_) fs::rename(f.tmp, dir_ / f.name);
  committed_ = true;
  if (!manifest_.enabled) return;
  for (const std::string& e : stale) {
    std::error_code ec;
    if (fs::is_regular_file(dir_ / e, ec)) fs::remove(dir_ / e, ec);
  }
  write_atomically(dir_, kManifestName, manifest_text(names, manifest_, status));
}

Manifest read_manifest(const fs::path& dir) {
  const fs::path p = dir / kManifestName;
  std::error_code ec;
  if (!fs::exists(p, ec)) return {};
  std::ifstream in(p, std::ios::binary);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  const bool ours = j.is_object() && j.contains("written_by") && j["written_by"] == "platoonsim" &&
                    j.contains("files") && j["files"].is_array();
  Manifest out_manifest;
  std::vector<std::string>& out = out_manifest.files;
  bool names_ok = ours;
  if (ours)
    for (const auto& f : j["files"]) {
      // a name in the folder itself, never a path elsewhere
      const bool plain = f.is_string() && !f.get<std::string>().empty() && f.get<std::string>()[0] != '.' &&
                         f.get<std::string>().find('/') == std::string::npos;
      if (!plain) names_ok = false;
      else out.push_back(f.get<std::string>());
    }
  if (!names_ok)
    throw InputError(Diagnostic{p.string(), 0, 0,
                                "is not a platoonsim manifest (a JSON object written_by \"platoonsim\" with a list "
                                "of the folder's file names); platoonsim will not replace files it cannot tell are "
                                "its own: choose another --out or remove it",
                                ""});
  if (j.contains("command") && j["command"].is_string()) out_manifest.command = j["command"].get<std::string>();
  if (j.contains("status") && j["status"].is_string()) out_manifest.status = j["status"].get<std::string>();
  return out_manifest;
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
