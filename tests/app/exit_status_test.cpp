// run_command_line, the one place where an error becomes an exit code: each kind of error a
// command can throw, and CLI11's own errors, give the documented code and a message without a
// library's text.
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <functional>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/exit_status.hpp"
#include "core/error.hpp"
#include "io/scene_error.hpp"

namespace clod {
namespace {

struct Result {
  int code = 0;
  std::string err;
};

// `clod job [--count N]`, whose callback throws what `fail` throws.
Result run(
    std::vector<std::string> args, const std::function<void()>& fail = [] {}) {
  CLI::App app{"clod"};
  app.require_subcommand(1);
  CLI::App* job = app.add_subcommand("job", "A command that fails on request");
  int count = 0;
  job->add_option("--count", count, "A number");
  job->callback(fail);
  app.add_subcommand("other", "Another command");
  args.insert(args.begin(), "clod");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  testing::internal::CaptureStderr();
  testing::internal::CaptureStdout();
  Result r;
  r.code = run_command_line(app, static_cast<int>(argv.size()), argv.data());
  testing::internal::GetCapturedStdout();
  r.err = testing::internal::GetCapturedStderr();
  return r;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(ExitStatus, SuccessIs0) {
  EXPECT_EQ(run({"job"}).code, 0);
  EXPECT_EQ(run({"--help"}).code, 0);
  EXPECT_EQ(run({"job", "--help"}).code, 0);
}

TEST(ExitStatus, EachKindOfErrorHasItsCode) {
  Result r = run({"job"}, [] { throw ResultError("the confirmation is outside tolerance"); });
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(contains(r.err, "clod job: failed: the confirmation is outside tolerance")) << r.err;

  r = run({"job"}, [] { throw InputError("scene.yaml", 3, "materials.soil", "must be positive"); });
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "clod job: error: scene.yaml:3: materials.soil: must be positive"))
      << r.err;

  r = run({"job"}, [] { throw RefusedError("runs/x: holds an earlier run"); });
  EXPECT_EQ(r.code, 3);
  EXPECT_TRUE(contains(r.err, "clod job: refused: runs/x: holds an earlier run")) << r.err;

  r = run({"job"}, [] { throw InternalError("the generated mesh is invalid"); });
  EXPECT_EQ(r.code, 4);
  EXPECT_TRUE(contains(r.err, "clod job: internal error: the generated mesh is invalid")) << r.err;

  r = run({"job"}, [] { throw std::runtime_error("an untyped failure"); });
  EXPECT_EQ(r.code, 4);
  EXPECT_TRUE(contains(r.err, "internal error: an untyped failure")) << r.err;
  EXPECT_TRUE(contains(r.err, "please report it")) << r.err;

  r = run({"job"}, [] { throw QuietExit{kExitBadInput}; });
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "");
}

TEST(ExitStatus, TheErrorTypesOfTheModulesAreInputErrors) {
  const Result r = run({"job"}, [] { throw SceneError("bad.yaml: a scene is a YAML mapping"); });
  EXPECT_EQ(r.code, 2);
}

TEST(ExitStatus, OutOfMemoryIs4WithoutTheLibrarysText) {
  for (const auto& fail : std::vector<std::function<void()>>{
           [] { throw std::bad_alloc(); },
           [] { throw std::length_error("cannot create std::vector larger than max_size()"); },
           [] { throw std::length_error("vector::_M_default_append"); }}) {
    const Result r = run({"job"}, fail);
    EXPECT_EQ(r.code, 4);
    EXPECT_FALSE(contains(r.err, "bad_alloc")) << r.err;
    EXPECT_FALSE(contains(r.err, "max_size")) << r.err;
    EXPECT_FALSE(contains(r.err, "_M_default_append")) << r.err;
    EXPECT_TRUE(contains(r.err, "ask for less")) << r.err;
  }
}

TEST(ExitStatus, Cli11UsageErrorsAre2) {
  // CLI11 itself exits with 106 (no subcommand), 109 (an extra argument), 105 (a conversion).
  Result r = run({});
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "clod: error: A subcommand is required")) << r.err;
  r = run({"job", "--nope"});
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "clod job: error:")) << r.err;
  EXPECT_TRUE(contains(r.err, "Run 'clod job --help'")) << r.err;
  r = run({"job", "--count", "abc"});
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "--count")) << r.err;
}

TEST(ExitStatus, UnknownCommandIs2AndNamed) {
  Result r = run({"jbo"});
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "unknown command 'jbo'; did you mean 'job'?")) << r.err;
  EXPECT_TRUE(contains(r.err, "The commands are: job other")) << r.err;
  r = run({"bogus", "x"});
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "unknown command 'bogus'.")) << r.err;
}

TEST(ExitStatus, InputErrorCarriesFileLineAndKey) {
  const InputError e("scene.yaml", 7, "particles[0].count", "lower count");
  EXPECT_EQ(e.file(), "scene.yaml");
  EXPECT_EQ(e.line(), 7);
  EXPECT_EQ(e.key(), "particles[0].count");
  EXPECT_STREQ(e.what(), "scene.yaml:7: particles[0].count: lower count");
  const InputError plain("--threads-per-run must be at least 1");
  EXPECT_EQ(plain.file(), "");
  EXPECT_EQ(plain.line(), 0);
}

}  // namespace
}  // namespace clod
