// `platoonsim view DIR`: one self-contained HTML page (docs/viewer.md) that replays a run from
// its FCD output (DIR/fcd.npz, DIR/network.json: docs/outputs.md). The page needs no network: the
// viewer's script and style and the run's records are inside it.
#pragma once
#include <filesystem>
#include <limits>
#include <string>

namespace psim {

struct ViewOptions {
  double begin = 0.0;  // s: the records shown
  double end = std::numeric_limits<double>::infinity();
  double every = 0.0;  // s between two records shown; 0: every record
};

// The page for the run in `dir`. InputError naming the file for a folder without FCD output or
// files that are not what `run --fcd` writes.
std::string view_page(const std::filesystem::path& dir, const ViewOptions& opt);

}  // namespace psim
