// platoonsim: the command-line program (apps/platoonsim/cli.cpp).
#include <cstdlib>

#include "command.hpp"

#if PSIM_HAVE_MIMALLOC
#include <mimalloc.h>
#endif

int main(int argc, char** argv) {
#if PSIM_HAVE_MIMALLOC
  // 2 MiB pages for the heap unless MIMALLOC_LARGE_OS_PAGES says otherwise (docs/performance.md,
  // "Memory pages"): where the kernel has none to give, small pages are used.
  if (!std::getenv("MIMALLOC_LARGE_OS_PAGES")) mi_option_set(mi_option_large_os_pages, 1);
#endif
  return psim::app::run_cli(argc, argv).status;
}
