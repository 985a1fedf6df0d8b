// unfurl: the command-line tool. Dispatches to one cmd_<verb>.cpp per subcommand and maps errors to
// exit codes: 0 ok, 1 runtime or input error, 2 usage error; every error is one line on stderr.
#include <cstring>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "cli/cli_args.h"
#include "cli/commands.h"

namespace {

const char* const kHelp =
    "unfurl - flatten curved surfaces piece by piece for undistorted texture mapping\n"
    "\n"
    "usage: unfurl <command> [options]        unfurl <command> --help for details\n"
    "\n"
    "commands:\n"
    "  sample    sample a built-in surface into a mesh file (OBJ, OFF, glTF, GLB)\n"
    "  flatten   flatten a built-in surface or a mesh file, write OBJ with vt and a JSON report\n"
    "  info      print the validation report of a mesh file\n"
    "  analyze   measure the distortion of any mesh's texture coordinates (table or JSON)\n"
    "  surfaces  list built-in surfaces, their parameters, and the flattening methods\n"
    "  render    flatten and render offscreen to PNG (split, pattern, heat-map views)\n"
    "  demo      flatten the cone, hemisphere and shoe last, print their distortion, write a gallery\n"
    "\n"
    "exit codes: 0 ok, 1 runtime or input error, 2 usage error\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace unfurl::cli;
  const std::vector<std::string> all(argv + 1, argv + argc);
  try {
    if (all.empty()) {
      std::cerr << "unfurl: no command given (try unfurl --help)\n";
      return 2;
    }
    const std::string cmd = all[0];
    const Args rest(all.begin() + 1, all.end());
    if (cmd == "--help" || cmd == "-h" || cmd == "help") {
      std::cout << kHelp;
      return 0;
    }
    if (cmd == "--version") {
      std::cout << "unfurl 0.1.0\n";
      return 0;
    }
    if (cmd == "sample") return cmd_sample(rest);
    if (cmd == "flatten") return cmd_flatten(rest);
    if (cmd == "info") return cmd_info(rest);
    if (cmd == "surfaces") return cmd_surfaces(rest);
    if (cmd == "demo") return cmd_demo(rest);
    if (cmd == "render") return cmd_render(rest);
    if (cmd == "analyze") return cmd_analyze(rest);
    throw UsageError("unknown command '" + cmd + "' (try unfurl --help)");
  } catch (const UsageError& e) {
    std::cerr << "unfurl: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "unfurl: " << e.what() << "\n";
    return 1;
  }
}
