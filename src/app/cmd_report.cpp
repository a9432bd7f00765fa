// clod report DIR: the report of a hole-forming comparison (clod holeform's output folder):
// force-time curves, maximum forces, sections coloured by layer, velocity maps at the two
// events, the disturbed zones, and the metrics beside the study's values.
#include "app/cmd_report.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "io/scene_error.hpp"
#include "io/tool_scripts.hpp"

namespace clod {

void write_holeform_report(const std::string& dir) {
  if (!std::filesystem::exists(std::filesystem::path(dir) / "metrics.json")) {
    throw SceneError(dir + ": no metrics.json; run clod holeform with --out " + dir + " first");
  }
  const std::string script = find_tool_script("plot_holeform.py", "clod report");
  const std::string command =
      shell_quote(python_interpreter()) + " " + shell_quote(script) + " " + shell_quote(dir);
  if (std::system(command.c_str()) != 0) {
    throw SceneError("clod report: " + command +
                     " failed; it needs python3 with numpy, matplotlib and markdown (Debian: "
                     "python3-matplotlib python3-markdown; set CLOD_PYTHON to choose the "
                     "interpreter)");
  }
}

void register_report_command(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  CLI::App* c = app.add_subcommand("report", "Figures and report of a clod holeform folder");
  c->add_option("dir", *dir, "Output folder of clod holeform")->required();
  c->callback([dir] {
    write_holeform_report(*dir);
    std::printf("report: %s/report.md (and report.html, figures/)\n", dir->c_str());
  });
}

}  // namespace clod
