// All-or-nothing output: files are written under temporary names in the output directory
// and renamed into place by commit(). If the run fails before commit(), the temporaries
// are removed and nothing half-written is left.
#pragma once
#include <filesystem>
#include <fstream>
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
  bool committed_ = false;
};

}  // namespace psim
