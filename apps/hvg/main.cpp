// hvg: the command line of the HVG post-processor. See docs/cli.md.
#include <cstdio>
#include <cstring>
#include <exception>
#include <functional>
#include <iostream>
#include <new>
#include <string>

#include "cli.h"
#include "hvg/util/error.h"
#include "output.h"

namespace {

// The subcommand the user named (for error messages), or "" if none.
std::string subcommandName(const CLI::App& app) {
  for (const CLI::App* sub : app.get_subcommands()) return sub->get_name();
  return "";
}

int runHvg(int argc, char** argv) {
  using namespace hvg::cli;
  CLI::App app{
      "hvg: Euclidean distance-optimal post-processing of grid paths with the homotopic "
      "visibility graph (Senthil Kumar, Aine, Likhachev, AAAI 2021).",
      "hvg"};
  app.require_subcommand(1, 1);
  app.set_version_flag("--version", HVG_VERSION);
  app.footer(
      "Run 'hvg <command> --help' for a command's options. Exit codes: 0 done, 1 bad input "
      "file, 2 usage error, 3 a result failed its check.");
  Action action;
  addPlanCommand(app, &action);
  addScenCommand(app, &action);
  addGenCommand(app, &action);
  addDemoCommand(app, &action);

  std::string names;
  bool known = false;
  for (const CLI::App* sub : app.get_subcommands(std::function<bool(CLI::App*)>{})) {
    names += (names.empty() ? "" : ", ") + sub->get_name();
    known = known || (argc > 1 && sub->get_name() == argv[1]);
  }
  if (argc > 1 && argv[1][0] != '-' && !known) {
    std::cerr << "hvg: error: unknown command '" << argv[1] << "'; valid commands: " << names
              << "\nRun 'hvg --help' for usage.\n";
    return kExitUsage;
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    const std::string sub = subcommandName(app);
    const std::string prog = sub.empty() ? "hvg" : "hvg " + sub;
    std::cerr << prog << ": error: " << e.what() << "\nRun '" << prog << " --help' for usage.\n";
    return kExitUsage;
  }

  const std::string prog = "hvg " + subcommandName(app);
  try {
    return action ? action() : kExitUsage;
  } catch (const UsageError& e) {
    std::cerr << prog << ": error: " << e.what() << "\nRun '" << prog << " --help' for usage.\n";
    return kExitUsage;
  } catch (const hvg::Error& e) {
    std::cerr << prog << ": error: " << e.what() << "\n";
    return kExitInput;
  } catch (const std::bad_alloc&) {
    std::cerr << prog << ": error: out of memory\n";
    return kExitInput;
  } catch (const std::exception& e) {
    std::cerr << prog << ": internal error: " << e.what() << "\n";
    return kExitInput;
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const int code = runHvg(argc, argv);
    hvg::cli::checkStandardOutput();  // what was printed reached its file, or the run failed
    return code;
  } catch (const hvg::Error& e) {
    std::cerr << "hvg: error: " << e.what() << "\n";
    return hvg::cli::kExitInput;
  } catch (...) {  // runHvg answers every exception itself; this only keeps main noexcept
    std::fputs("hvg: internal error\n", stderr);
    return 1;
  }
}
