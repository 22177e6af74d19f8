// platoonsim view DIR: DIR/view.html, a self-contained replay of a run recorded with
// `run --fcd` (docs/viewer.md).
#include <fmt/format.h>
#include <iostream>

#include "command.hpp"
#include "core/diag.hpp"
#include "view/page.hpp"

namespace psim::app {

namespace {

struct ViewCommand {
  std::string dir;
  ViewOptions opt;
};

int run(const ViewCommand& o) {
  if (!std::filesystem::is_directory(o.dir))
    throw InputError(Diagnostic{o.dir, 0, 0, "is not a folder of a run's outputs", ""});
  if (o.opt.end < o.opt.begin) throw InputError(fmt::format("--end {} is before --begin {}", o.opt.end, o.opt.begin));
  const std::string page = view_page(o.dir, o.opt);
  // beside the run's files, added to its manifest (docs/outputs.md, "Output folders")
  OutputDir out(o.dir, added_manifest("view " + o.dir, {"view.html"}));
  out.write("view.html", page);
  out.commit();
  std::cout << fmt::format("wrote {}/view.html ({:.1f} MB): open it in a browser\n", o.dir,
                           static_cast<double>(page.size()) / 1e6);
  return 0;
}

}  // namespace

Handler setup_view(CLI::App& sub) {
  auto o = std::make_shared<ViewCommand>();
  sub.add_option("dir", o->dir, "output folder of `platoonsim run ... --fcd --out DIR`")->required();
  sub.add_option("--begin", o->opt.begin, "first time shown, s (default 0)")->check(finite_in(0.0, 1e9));
  sub.add_option("--end", o->opt.end, "last time shown, s (default: the last record)")->check(finite_in(0.0, 1e9));
  sub.add_option("--every", o->opt.every, "s between two records shown (default: every record)")
      ->check(finite_in(0.0, 86400.0));
  return [o] { return run(*o); };
}

}  // namespace psim::app
