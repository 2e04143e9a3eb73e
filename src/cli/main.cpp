// phongview's entry point: dispatches subcommands and is the one place that
// turns errors into exit statuses and one-line messages.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/usage.hpp"
#include "context/driver_pinning.hpp"
#include "context/gl_context.hpp"
#include "base/input_error.hpp"
#include "base/quote.hpp"

namespace {

int dispatch(const std::vector<std::string>& argv) {
  if (!argv.empty() && (argv[0] == "--help" || argv[0] == "-h" || argv[0] == "help")) {
    std::fputs(pv::usage_text(), stdout);
    return pv::kExitOk;
  }
  if (!argv.empty() && argv[0] == "--version") {
    std::fputs(pv::version_text(), stdout);
    return pv::kExitOk;
  }
  const std::vector<std::string> rest(argv.size() > 1 ? argv.begin() + 1 : argv.end(), argv.end());
  if (!argv.empty()) {
    const std::string& cmd = argv[0];
    if (cmd == "render") return pv::run_render(rest);
    if (cmd == "probe") return pv::run_probe(rest);
    if (cmd == "normals") return pv::run_normals(rest);
    if (cmd == "bench") return pv::run_bench(rest);
    if (cmd == "sweep") return pv::run_sweep(rest);
  }
  return pv::run_viewer(argv);
}

// Large buffers (a mesh file's bytes, its positions, the vertex buffers, the
// driver's copies, and the driver's own framebuffers and code) are touched
// once, page by page, and on a virtual machine a 4 KiB page fault costs more
// than writing the page. glibc backs large allocations with transparent huge
// pages when glibc.malloc.hugetlb=1 is set, but reads its tunables only at
// start-up, so phongview re-executes itself once with it set where that pays:
// for every command that creates a GL context, and for any input file large
// enough that its faults outweigh a second start-up (kHugePageInputBytes).
// This reaches every allocation, the driver's included; geometry/prefault.hpp
// answers another part of the same cost, spreading the faults of the
// readers' own arrays over two threads, and each pays without the other
// (bench/ab_binaries.py, this binary against a wrapper that sets
// PHONGVIEW_NO_HUGEPAGES=1, or against a build without prefault).
// PHONGVIEW_NO_HUGEPAGES=1 opts out; sanitizer builds (their own allocator)
// skip it.
#if !PV_ADDRESS_SANITIZER
constexpr std::uintmax_t kHugePageInputBytes = 8u << 20;

bool has_large_input(int argc, char** argv) {
  std::error_code ec;
  for (int i = 1; i < argc; ++i)
    if (std::filesystem::is_regular_file(argv[i], ec) &&
        std::filesystem::file_size(argv[i], ec) >= kHugePageInputBytes)
      return true;
  return false;
}

// Every command but these draws with a GL context (render, probe, sweep, bench, the viewer).
bool creates_gl_context(int argc, char** argv) {
  if (argc < 2) return true;  // the viewer
  for (const char* cpu_only : {"--help", "-h", "help", "--version", "normals"})
    if (std::strcmp(argv[1], cpu_only) == 0) return false;
  return true;
}
#endif

void reexec_with_huge_pages(int argc, char** argv) {
#if !PV_ADDRESS_SANITIZER
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (std::getenv("PHONGVIEW_NO_HUGEPAGES") || (tunables && std::strstr(tunables, "glibc.malloc.hugetlb")))
    return;
  if (!creates_gl_context(argc, argv) && !has_large_input(argc, argv)) return;
  const std::string value = tunables && *tunables ? std::string(tunables) + ":glibc.malloc.hugetlb=1"
                                                  : std::string("glibc.malloc.hugetlb=1");
  if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
  execv("/proc/self/exe", argv);  // returns only on failure: carry on without
  unsetenv("GLIBC_TUNABLES");
  if (tunables) setenv("GLIBC_TUNABLES", tunables, 1);
#else
  (void)argc;
  (void)argv;
#endif
}

}  // namespace

int main(int argc, char** argv) {
  reexec_with_huge_pages(argc, argv);
  std::vector<std::string> args(argv + 1, argv + argc);
  try {
    return dispatch(args);
  } catch (const pv::InputError& e) {  // what() is quoted already; quoting again changes nothing
    std::fprintf(stderr, "phongview: error: %s\n", pv::quote_input(e.what(), 2000).c_str());
    return pv::kExitBadInput;
  } catch (const pv::GlContextError& e) {
    std::fprintf(stderr, "phongview: error: %s\n", pv::quote_input(e.what(), 2000).c_str());
    return pv::kExitNoContext;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "phongview: error: out of memory\n");
    return pv::kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "phongview: error: %s\n", pv::quote_input(e.what(), 2000).c_str());
    return 1;
  }
}
