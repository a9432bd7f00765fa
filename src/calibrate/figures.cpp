#include "calibrate/figures.hpp"

#include <algorithm>
#include <cstdlib>

#include "calibrate/batch.hpp"
#include "calibrate/scene_keys.hpp"
#include "calibrate/subprocess_runner.hpp"
#include "io/tool_scripts.hpp"

namespace fs = std::filesystem;

namespace clod::calibrate {

fs::path find_tool(const std::string& name, const std::string& /*exe*/) {
  try {
    return find_tool_script(name, "clod calibrate");
  } catch (const std::exception&) {
    return {};  // the caller reports the missing figures in the report's notes
  }
}

std::vector<std::string> draw_figures(const fs::path& dir, const std::string& exe,
                                      const ReposeOptions& measure, bool confirmed,
                                      std::vector<std::string>& notes) {
  const fs::path figures = dir / "figures";
  fs::create_directories(figures);
  const std::string log = (figures / "figures.log").string();
  const fs::path script = find_tool("plot_calibration.py", exe);
  if (script.empty()) {
    notes.push_back("figures: tools/plot_calibration.py not found (set CLOD_TOOLS_DIR)");
  } else {
    const int status = run_process({python_interpreter(), script.string(),
                                    (dir / "calibration.json").string(), figures.string()},
                                   log);
    if (status != 0) {
      notes.push_back("figures: " + script.string() + " failed (exit status " +
                      std::to_string(status) + "; it needs python3 with matplotlib), see " + log);
    }
  }
  if (confirmed) {
    // The same measurement options as the calibration's, so that the picture shows its angle.
    std::vector<std::string> argv = {
        exe,
        "repose",
        point_dir(dir / "confirmation", 1).string(),
        "--directions",
        std::to_string(measure.directions),
        "--first-azimuth",
        format_value(measure.first_azimuth_deg),
        "--fit-range",
        format_value(measure.fit_low) + "," + format_value(measure.fit_high),
        "--apex-fraction",
        format_value(measure.apex_fraction),
        "--min-pile-fraction",
        format_value(measure.min_pile_fraction),
        "--plot",
        (figures / "confirmation_pile.png").string()};
    if (measure.bin_width > 0.0)
      argv.insert(argv.end(), {"--bin-width", format_value(measure.bin_width)});
    if (measure.strip_half_width > 0.0) {
      argv.insert(argv.end(), {"--strip-half-width", format_value(measure.strip_half_width)});
    }
    const int status = run_process(argv, log);
    if (status != 0) {
      notes.push_back("figures: clod repose --plot of the confirmation failed, see " + log);
    }
  }
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(figures)) {
    if (entry.path().extension() == ".png") names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace clod::calibrate
