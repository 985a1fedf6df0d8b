#pragma once
/// The subcommands of `unfurl`; each returns the process exit code (0 ok) and throws UsageError for
/// command-line mistakes, unfurl::IoError / InvalidInput / SolverError for runtime failures.
#include <string>
#include <vector>

namespace unfurl::cli {

using Args = std::vector<std::string>;

int cmd_sample(const Args& args);
int cmd_flatten(const Args& args);
int cmd_info(const Args& args);
int cmd_surfaces(const Args& args);
int cmd_demo(const Args& args);
int cmd_render(const Args& args);
int cmd_analyze(const Args& args);
int cmd_curve(const Args& args);

/// Help texts, printed by `unfurl <command> --help` and collected into the README's reference.
extern const char* const kSampleHelp;
extern const char* const kFlattenHelp;
extern const char* const kInfoHelp;
extern const char* const kSurfacesHelp;
extern const char* const kDemoHelp;
extern const char* const kRenderHelp;
extern const char* const kAnalyzeHelp;
extern const char* const kCurveHelp;

}  // namespace unfurl::cli
