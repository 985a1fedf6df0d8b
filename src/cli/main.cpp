// unfurl: the command-line tool. Dispatches to one cmd_<verb>.cpp per subcommand and maps errors to
// exit codes: 0 ok, 1 runtime or input error, 2 usage error; every error is one line on stderr.
#include <cstring>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "cli/parse/output_file.h"
#include "cli/parse/did_you_mean.h"
#include "cli/parse/version.h"

namespace {

const char* const kHelp =
    "unfurl - flatten curved surfaces piece by piece for undistorted texture mapping\n"
    "\n"
    "usage: unfurl <command> [options]        unfurl help <command> (or <command> --help) for details\n"
    "       unfurl --version\n"
    "\n"
    "commands:\n"
    "  sample    sample a built-in or formula surface into a mesh file (OBJ, OFF, glTF, GLB)\n"
    "  flatten   flatten a built-in or formula surface or a mesh file, write OBJ with vt and a report\n"
    "  info      print the validation report of a mesh file\n"
    "  analyze   measure the distortion of any mesh's texture coordinates (table or JSON)\n"
    "  surfaces  list built-in surfaces, their parameters, and the flattening methods\n"
    "  render    flatten and render offscreen to PNG (split, pattern, heat-map views)\n"
    "  curve     draw curves on a mesh from picked points, smooth them within a deviation bound\n"
    "  demo      flatten the cone, hemisphere and shoe last, print their distortion, write a gallery\n"
    "\n"
    "exit codes: 0 ok, 1 runtime or input error, 2 usage error\n"
    "conventions: --out - writes a single output to standard output; outputs are written to a\n"
    "temporary file and renamed, all at once, when every one succeeded; --quiet (flatten, render)\n"
    "hides the progress bar drawn on a terminal's stderr for work over a second\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace unfurl::cli;
  const std::vector<std::string> all(argv + 1, argv + argc);
  const std::vector<std::pair<std::string, int (*)(const Args&)>> commands = {
      {"sample", cmd_sample},   {"flatten", cmd_flatten}, {"info", cmd_info},      {"surfaces", cmd_surfaces},
      {"demo", cmd_demo},       {"render", cmd_render},   {"analyze", cmd_analyze},
      {"curve", cmd_curve}};
  std::vector<std::string> names;
  for (const auto& c : commands) names.push_back(c.first);
  try {
    if (all.empty()) {
      std::cerr << "unfurl: no command given (try unfurl --help)\n";
      return 2;
    }
    std::string cmd = all[0];
    Args rest(all.begin() + 1, all.end());
    int code = -1;
    if (cmd == "--help" || cmd == "-h" || (cmd == "help" && rest.empty())) {
      std::cout << kHelp;
      code = 0;
    } else if (cmd == "--version" || cmd == "-V") {
      if (!rest.empty()) throw UsageError("--version takes no arguments");
      std::cout << "unfurl " << kVersion << "\n";
      code = 0;
    } else if (cmd == "help") {  // help CMD: the same text as CMD --help
      if (rest.size() != 1) throw UsageError("help: expected one command name (unfurl help flatten)");
      cmd = rest[0];
      rest = {"--help"};
    }
    if (code < 0) {
      for (const auto& c : commands)
        if (c.first == cmd) code = c.second(rest);
      if (code < 0) throw UsageError("unknown command '" + cmd + "'" + did_you_mean(cmd, names) + " (try unfurl --help)");
    }
    check_stdout();  // a full disk or a closed pipe on standard output is an error, not a success
    return code;
  } catch (const UsageError& e) {
    std::cerr << "unfurl: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "unfurl: " << e.what() << "\n";
    return 1;
  }
}
