#include "app/exit_status.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/scene_error.hpp"

namespace clod {

namespace {

// "clod doe analyze": the program and the subcommands chosen so far, to prefix messages with.
std::string command_path(const CLI::App& app) {
  std::string path = "clod";
  const CLI::App* at = &app;
  for (auto chosen = at->get_subcommands(); !chosen.empty(); chosen = at->get_subcommands()) {
    at = chosen.front();
    path += " " + at->get_name();
  }
  return path;
}

// CLI11 answers "clod bogus" with "A subcommand is required"; this names the word instead, and
// the commands there are. Empty when argv[1] is an option or a known command.
std::string unknown_command(CLI::App& app, int argc, const char* const* argv) {
  if (argc < 2 || argv[1][0] == '-') return "";
  const std::string word = argv[1];
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (sub->check_name(word)) return "";
    names.push_back(sub->get_name());
  }
  std::string message = "unknown command '" + word + "'";
  const std::string suggestion = closest_word(word, names);
  message += suggestion.empty() ? "." : "; did you mean '" + suggestion + "'?";
  message += " The commands are:";
  for (const std::string& n : names) message += " " + n;
  return message + " (clod --help describes them)";
}

void report(const std::string& path, const char* label, const std::string& message) {
  // What the command printed so far comes first.
  std::cout.flush();
  std::fflush(stdout);
  std::cerr << path << ": " << label << ": " << message << std::endl;
}

}  // namespace

int run_command_line(CLI::App& app, int argc, const char* const* argv) {
  if (const std::string unknown = unknown_command(app, argc, argv); !unknown.empty()) {
    report("clod", "error", unknown);
    return kExitBadInput;
  }
  try {
    app.parse(argc, argv);
    return kExitSuccess;
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // CLI11's own exit codes (104-106, ...) differ by error; every usage error is 2 here.
    const std::string path = command_path(app);
    report(path, "error", std::string(e.what()) + "\nRun '" + path + " --help' for the options.");
    return kExitBadInput;
  } catch (const QuietExit& e) {
    return e.code;
  } catch (const ResultError& e) {
    report(command_path(app), "failed", e.what());
    return kExitResultFailed;
  } catch (const InputError& e) {
    report(command_path(app), "error", e.what());
    return kExitBadInput;
  } catch (const RefusedError& e) {
    report(command_path(app), "refused", e.what());
    return kExitRefused;
  } catch (const InternalError& e) {
    report(command_path(app), "internal error", e.what());
    return kExitInternal;
  } catch (const std::bad_alloc&) {
    report(command_path(app), "error",
           "out of memory: this machine cannot hold what was asked for; ask for less (particle "
           "counts, sizes, --segments, --directions)");
    return kExitInternal;
  } catch (const std::length_error&) {
    report(command_path(app), "error",
           "a size asked for is too large to allocate; ask for less (particle counts, sizes, "
           "--segments, --directions)");
    return kExitInternal;
  } catch (const std::filesystem::filesystem_error& e) {
    // A path that cannot be read or written (permissions, a file where a folder belongs).
    report(command_path(app), "error",
           e.path1().string() + ": " + e.code().message() + "; check the path and its permissions");
    return kExitBadInput;
  } catch (const std::exception& e) {
    // Every error a user can cause is one of the kinds above: this one is a fault of Clod.
    report(command_path(app), "internal error",
           std::string(e.what()) +
               " (a fault of Clod, not of the input: please report it with the "
               "command that gave it)");
    return kExitInternal;
  }
}

}  // namespace clod
