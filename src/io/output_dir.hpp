// All-or-nothing output: files are written under temporary names in the output directory
// and renamed into place by commit(). If the run fails before commit(), the temporaries
// are removed, and so is the directory if this run created it; nothing half-written is left.
// Temporaries left by a killed process (".NAME.tmp.PID" of a PID no longer running) are
// removed when the next OutputDir opens the directory. docs/reliability.md.
#pragma once
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace psim {

class OutputDir {
 public:
  explicit OutputDir(std::filesystem::path dir);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  // A stream for DIR/name; valid until commit().
  std::ostream& open(const std::string& name);
  void write(const std::string& name, const std::string& content);
  void commit();
  const std::filesystem::path& path() const { return dir_; }

 private:
  struct File {
    std::string name;
    std::filesystem::path tmp;
    std::unique_ptr<std::ofstream> stream;
  };
  std::filesystem::path dir_;
  std::vector<File> files_;
  bool created_ = false;
  bool committed_ = false;
};

// Removes DIR's temporaries of processes that no longer run (a kill -9 during a write).
void remove_stale_temporaries(const std::filesystem::path& dir);

// Empties a directory that holds only files platoonsim writes there (`ours` says which names
// those are). An entry that is not ours is never deleted: it is an InputError naming it.
void clear_own_files(const std::filesystem::path& dir, const std::function<bool(const std::string&)>& ours,
                     const std::string& what);

}  // namespace psim
