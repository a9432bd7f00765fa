#include <algorithm>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/cmd_doe.hpp"
#include "app/exit_status.hpp"
#include "core/error.hpp"
#include "doe/csv.hpp"
#include "harness.hpp"
#include "scratch.hpp"

namespace clod::fuzz {

namespace {

// Swaps a stream's buffer for the duration of a call.
class Redirect {
 public:
  Redirect(std::ostream& stream, std::streambuf* to) : stream_(stream), old_(stream.rdbuf(to)) {}
  ~Redirect() { stream_.rdbuf(old_); }
  Redirect(const Redirect&) = delete;
  Redirect& operator=(const Redirect&) = delete;

 private:
  std::ostream& stream_;
  std::streambuf* old_;
};

}  // namespace

void doe_table(std::string_view bytes) {
  // The header names the columns to analyse, as a user would: the last is the response, and
  // the factors are the first (up to three) others, but for a run number and the actual
  // levels (`<factor>_actual`, which analyze reads by itself).
  std::vector<std::string> header;
  try {
    header = doe::parse_csv(bytes, "fuzz.csv").header;
  } catch (const InputError&) {
    return;  // refused by the command the same way
  }
  std::string factors;
  int count = 0;
  for (std::size_t j = 0; j + 1 < header.size() && count < 3; ++j) {
    const std::string& h = header[j];
    if (h == "run" || (h.size() > 7 && h.ends_with("_actual"))) continue;
    factors += (count++ ? "," : "") + h;
  }
  if (count == 0) return;
  // The options follow from the input's size, so that mutations reach every model, the
  // reduction, the target search and both output formats.
  const std::size_t n = bytes.size();
  static const ScratchFolder folder("doe");
  std::vector<std::string> args = {"clod",
                                   "doe",
                                   "analyze",
                                   folder.write("table.csv", bytes),
                                   "--factors=" + factors,
                                   "--response=" + header.back(),
                                   std::string("--model=") + (n % 3 == 0   ? "linear"
                                                              : n % 3 == 1 ? "interaction"
                                                                           : "quadratic")};
  if (n / 3 % 2) args.push_back("--reduce");
  if (n / 6 % 2) args.push_back("--target=1");
  if (n / 12 % 2) args.push_back("--json");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());

  std::ostringstream out, err;
  int code = 0;
  {
    const Redirect quiet_out(std::cout, out.rdbuf());
    const Redirect quiet_err(std::cerr, err.rdbuf());
    CLI::App app{"clod"};
    register_doe_command(app);
    code = run_command_line(app, static_cast<int>(argv.size()), argv.data());
  }
  // 0 analysed, 1 a failed target search, 2 refused as bad input: the command's own answers.
  if (code == kExitInternal) throw std::logic_error("doe analyze: internal error: " + err.str());
}

}  // namespace clod::fuzz
