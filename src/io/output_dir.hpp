// All-or-nothing output: files are written under temporary names in the output directory
// and renamed into place by commit(). If the run fails before commit(), the temporaries
// are removed, and so is the directory if this run created it; nothing half-written is left.
// Temporaries left by a killed process (".NAME.tmp.PID" of a PID no longer running) are
// removed when the next OutputDir opens the directory. docs/reliability.md.
//
// With a manifest (the commands that write one set of files: run, discharge, export-sumo),
// commit() also writes DIR/manifest.json, the list of the files of this run and its status.
// A new run into a folder of an earlier one replaces that whole set: files of the earlier set
// that this run does not write are removed. Files that platoonsim did not write are never
// removed, and a folder that holds any is refused unless `allow_other_files` is set.
#pragma once
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace psim {

// DIR/manifest.json (empty if there is none): the files of the run that wrote it, its command
// and its status.
struct Manifest {
  std::string command, status;
  std::vector<std::string> files;
};
// InputError if DIR/manifest.json is there but is not a platoonsim manifest.
Manifest read_manifest(const std::filesystem::path& dir);

struct ManifestOptions {
  bool enabled = false;
  bool allow_other_files = false;  // write beside files platoonsim did not write (they are kept)
  // The names this command may write: with allow_other_files, a file of one of these names that
  // platoonsim did not write is refused, since the run would replace it.
  std::vector<std::string> may_write;
  std::string command;             // the command line, for the manifest
  std::string option = "--out";    // the flag that named the folder, for the refusal
  // Add this commit's files to the earlier run's set instead of replacing it (a page or plots
  // made from a run's outputs, written beside them).
  bool add_to_earlier = false;
};

class OutputDir {
 public:
  explicit OutputDir(std::filesystem::path dir, ManifestOptions manifest = {});
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  // A stream for DIR/name; valid until commit().
  std::ostream& open(const std::string& name);
  void write(const std::string& name, const std::string& content);
  // `status`: "complete", or why the run stopped early ("gridlock", "invariant"), in the manifest.
  void commit(const std::string& status = "complete");
  const std::filesystem::path& path() const { return dir_; }

 private:
  struct File {
    std::string name;
    std::filesystem::path tmp;
    std::unique_ptr<std::ofstream> stream;
  };
  std::filesystem::path dir_;
  std::vector<File> files_;
  ManifestOptions manifest_;
  Manifest earlier_;  // the folder's manifest when this OutputDir opened it
  bool created_ = false;
  bool committed_ = false;
};

inline constexpr const char* kManifestName = "manifest.json";


// Removes DIR's temporaries of processes that no longer run (a kill -9 during a write).
void remove_stale_temporaries(const std::filesystem::path& dir);

// Empties a directory that holds only files platoonsim writes there (`ours` says which names
// those are). An entry that is not ours is never deleted: it is an InputError naming it.
void clear_own_files(const std::filesystem::path& dir, const std::function<bool(const std::string&)>& ours,
                     const std::string& what);

}  // namespace psim
