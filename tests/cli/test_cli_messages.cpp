// Command-line misuse (issue 15): every parse error is one line starting "meshsmooth: " with exit
// 2, an unknown command is called one, and each names where to find the help.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>

#include "tests/support/test_io_util.h"

using namespace meshsmooth::test;

namespace {

int run(const TempDir& dir, const std::string& args, std::string& err) {
  const std::string log = dir.file("stderr.txt");
  const int rc = std::system((std::string(MESHSMOOTH_CLI) + " " + args + " 2>" + log).c_str());
  err = read_text(log);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

}  // namespace

TEST(CliMessages, ParseErrorsAreOnePrefixedLineWithExitTwo) {
  TempDir dir;
  const std::pair<std::string, std::string> cases[] = {
      {"frob",
       "meshsmooth: unknown command 'frob' (commands: compare, convert, generate, smooth, "
       "stats)"},
      {"", "meshsmooth: no command given (commands: "},
      {"--frob", "meshsmooth: unknown option '--frob' before a command"},
      {"smooth", "meshsmooth: IN is required (meshsmooth smooth --help)"},
      {"stats --bins x in.obj", "(meshsmooth stats --help)"},
      {"smooth in.obj -o out.obj --frob", "--frob (meshsmooth smooth --help)"},
  };
  for (const auto& [args, want] : cases) {
    SCOPED_TRACE(args);
    std::string err;
    EXPECT_EQ(run(dir, args, err), 2);
    EXPECT_NE(err.find(want), std::string::npos) << err;
    EXPECT_EQ(err.rfind("meshsmooth: ", 0), 0u) << err;
    EXPECT_EQ(err.find('\n'), err.size() - 1) << err;
  }
}
