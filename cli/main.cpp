// yieldtrack: plan, verify and certify yield references for age-structured
// chemostats. Exit codes: 0 success, 2 bad input (the message names the
// field, the value and the rule), 1 internal or numerical failure.
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cli/commands.h"
#include <yieldtrack/io/json_util.h>
#include <yieldtrack/model/errors.h>

namespace {

// The heap on transparent huge pages. On a virtual machine every fresh 4 KB
// page costs a fault of about 9 us (measured here: 500 pages, 4.6 ms), while a
// fresh 2 MB page costs about as much as one: a command's 100 to 300 heap
// faults cost it 1 to 3 ms. The heap is made to grow 16 MB at a time
// (untouched pages cost nothing), a block that is never touched fills the
// free space at its top (where the next blocks come from: the break minus
// mallinfo2's keepcost) up to a page before the next 2 MB boundary, and the
// range from the boundary on is advised MADV_HUGEPAGE, so that the blocks
// malloc hands out next lie in huge pages. The page left before the boundary
// takes malloc's header of the free space, which would otherwise map the first
// huge page with small pages before the advice. Where transparent huge pages
// are off the advice changes nothing. Under a sanitizer, whose allocator does
// not use this heap, nothing is done. The filler stays allocated (at most 2 MB
// of address space, no memory), held by a static that the compiler may not
// drop, so that leak checkers see it reachable.
void use_huge_pages_for_the_heap() {
#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20, kPage = 4096;
  static void* volatile filler = nullptr;
  mallopt(M_TOP_PAD, 16 << 20);
  const auto top = reinterpret_cast<std::uintptr_t>(sbrk(0)) - mallinfo2().keepcost;
  const std::uintptr_t boundary = (top + 2 * kPage + kHuge - 1) & ~(kHuge - 1);
  filler = std::malloc(boundary - top - kPage);
  if (filler == nullptr) return;
  const std::uintptr_t end = reinterpret_cast<std::uintptr_t>(sbrk(0)) & ~(kHuge - 1);
  if (end > boundary) madvise(reinterpret_cast<void*>(boundary), end - boundary, MADV_HUGEPAGE);
#endif
}

}  // namespace

int main(int argc, char** argv) {
  using namespace yieldtrack;
  // A command allocates and frees vectors of 100 KB to a few MB many times over
  // (samples, series, plant tables). glibc's defaults hand every block above
  // 128 KB to mmap and return freed memory above 128 KB to the system, so each
  // such vector costs fresh, zero-filled pages (a page fault each, ~10 us on a
  // virtual machine). Keeping them in the heap, and up to 64 MB of freed memory
  // for reuse, saves ~80 page faults of a verify-tracking run.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
  use_huge_pages_for_the_heap();
  CLI::App app{
      "yieldtrack: yield-reference planning, tracking verification and certification\n"
      "for age-structured chemostats (McKendrick-von Foerster model).\n\n"
      "Example:\n  yieldtrack analyze-model examples/paper/model.json\n",
      "yieldtrack"};
  app.set_version_flag("--version", std::string("yieldtrack ") + YIELDTRACK_VERSION);
  app.require_subcommand(1);
  cli::Action action;
  const std::pair<const char*, void (*)(CLI::App&, cli::Action&, bool)> commands[] = {
      {"analyze-model", cli::add_analyze_model_command},
      {"verify-tracking", cli::add_verify_tracking_command},
      {"certify", cli::add_certify_command},
      {"tune", cli::add_tune_command},
      {"plan-reference", cli::add_plan_reference_command},
      {"pipeline", cli::add_pipeline_command},
      {"sweep", cli::add_sweep_command},
      {"fit", cli::add_fit_command},
      {"design-experiment", cli::add_design_experiment_command}};
  for (const auto& [name, add] : commands)
    add(app, action, std::any_of(argv + 1, argv + argc, [&](const char* a) {
          return a == std::string_view(name);
        }));
  if (argc > 1 && argv[1][0] != '-') {  // name the unknown command, suggest the nearest
    std::vector<std::string> names;
    for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
    if (std::find(names.begin(), names.end(), argv[1]) == names.end()) {
      const std::string near = io::closest_key(argv[1], names);
      std::cerr << "yieldtrack: error: " << argv[1] << ": unknown command"
                << (near.empty() ? "" : "; did you mean " + near + "?")
                << " (yieldtrack --help lists the commands)\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    return action ? action() : 2;
  } catch (const InputError& e) {
    std::cerr << "yieldtrack: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "yieldtrack: internal error: " << e.what() << "\n";
    return 1;
  }
}
