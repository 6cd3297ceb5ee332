// continuum: the one executable (FORMAT.md "One executable"). A first argument naming a verb runs it
// headless (never touching GLFW or the display); otherwise the arguments are the editor's.
#include <csignal>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "app/cli/bench_edit.hpp"
#include "app/cli/cli.hpp"
#include "app/cli/render.hpp"
#include "app/cli/replay.hpp"
#include "app/offscreen.hpp"
#include "app/options.hpp"
#include "app/window.hpp"

int main(int argc, char** argv) {
  using namespace continuum;
  // Past a file-size limit (ulimit -f) a write then fails with EFBIG, which every writer reports and cleans up
  // after (core::writeFileAtomic), instead of the process dying of SIGXFSZ with a temporary file left behind.
  std::signal(SIGXFSZ, SIG_IGN);
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && args.front() == "render")  // The one verb that needs GL (offscreen, never a window).
    return app::runRenderVerb({args.begin() + 1, args.end()}, std::cin, std::cout, std::cerr);
  if (args.size() >= 2 && args[0] == "bench" && args[1] == "edit")  // The editor's controller and scene.
    return app::runBenchEdit({args.begin() + 2, args.end()}, std::cin, std::cout, std::cerr);
  if (!args.empty() && args.front() == "replay")  // Offscreen too: the editor without a window.
    return app::runReplayVerb({args.begin() + 1, args.end()}, std::cin, std::cout, std::cerr);
  if (!args.empty() && cli::isVerb(args.front())) return cli::runVerb(args, std::cin, std::cout, std::cerr);

  auto options = app::parseEditorOptions(args);
  if (!options) {
    std::cerr << options.error().message << "\n";
    return 2;
  }
  if (options->help) {
    std::cout << cli::topLevelUsage() << "\n" << app::editorUsage();
    return 0;
  }
  try {
    if (options->offscreenPng) return app::runOffscreen(*options, std::cin, std::cerr);
    return app::runWindow(*options, std::cin, std::cerr);
  } catch (const std::bad_alloc&) {  // A message and exit 1, not an abort.
    std::cerr << "continuum: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "continuum: internal error: " << e.what() << "\n";
    return 1;
  }
}
