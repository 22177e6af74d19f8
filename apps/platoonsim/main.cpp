// platoonsim: the command-line program (apps/platoonsim/cli.cpp).
#include <string_view>

#include "command.hpp"

#if PSIM_HAVE_MIMALLOC
#include <mimalloc.h>

namespace {

// 2 MiB pages for the whole heap, its first segment included, unless MIMALLOC_LARGE_OS_PAGES
// or MIMALLOC_EAGER_COMMIT_DELAY say otherwise (docs/performance.md, "Memory pages and reading"
// and "The heap's first segment in 2 MiB pages"): where the kernel has none to give, small
// pages are used. mimalloc reads its options once, before the
// first allocation, and a scenario of a few thousand vehicles lives in its first segment, so
// they are set before any shared library starts (the executable's pre-initialization, which
// runs before them and allocates nothing here; the C library's getenv is not ready yet, so the
// environment is read as passed).
bool in_environment(char** envp, std::string_view name) {
  for (char** e = envp; e && *e; ++e) {
    const std::string_view entry(*e);
    if (entry.size() > name.size() && entry.substr(0, name.size()) == name && entry[name.size()] == '=') return true;
  }
  return false;
}

void large_pages(int, char**, char** envp) {
  if (!in_environment(envp, "MIMALLOC_LARGE_OS_PAGES")) mi_option_set(mi_option_large_os_pages, 1);
  if (!in_environment(envp, "MIMALLOC_EAGER_COMMIT_DELAY")) mi_option_set(mi_option_eager_commit_delay, 0);
  // 1 GiB of address space set aside for the heap (touched only as used): what is freed there,
  // the input files' texts and documents, is used again for what is built after, where memory
  // given back to the kernel would have to be zeroed anew (docs/performance.md, "Fresh memory")
  if (!in_environment(envp, "MIMALLOC_RESERVE_OS_MEMORY")) mi_option_set(mi_option_reserve_os_memory, 1L << 20);
}

[[gnu::section(".preinit_array"), gnu::used]] void (*const preinit_large_pages)(int, char**, char**) = large_pages;

}  // namespace
#endif

int main(int argc, char** argv) { return psim::app::run_cli(argc, argv).status; }
