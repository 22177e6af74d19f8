// The --out folder's manifest and --keep-other-files, shared by the commands that write one set
// of files (run, discharge, export-sumo), and the manifest of the commands that add files to a
// run's folder (view, plot; docs/outputs.md, "Output folders").
#include "command.hpp"

namespace psim::app {

ManifestOptions run_manifest(const std::string& command, bool keep_other_files) {
  ManifestOptions m;
  m.enabled = true;
  m.allow_other_files = keep_other_files;
  m.command = "platoonsim " + command;
  return m;
}

ManifestOptions added_manifest(const std::string& command, std::vector<std::string> names) {
  ManifestOptions m = run_manifest(command, true);
  m.add_to_earlier = true;
  m.may_write = std::move(names);
  return m;
}

void add_keep_other_files(CLI::App& sub, bool& flag) {
  sub.add_flag("--keep-other-files", flag,
               "write into an --out folder that holds files platoonsim did not write (they are kept; the files of an "
               "earlier platoonsim run there are replaced)");
}

}  // namespace psim::app
