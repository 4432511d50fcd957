// The plotting scripts are started without a shell: arguments reach the script exactly as given
// (spaces, quotes and $ in a result folder's name included), a failing or missing script is one
// warning and `false`, never an exception, and FERRO_SCRIPTS_DIR chooses the scripts.

#include "results/plot_scripts.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace ferro::results {
namespace {

namespace fs = std::filesystem;

/* A scripts folder for one test, selected through FERRO_SCRIPTS_DIR while the test runs. */
class PlotScripts : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("ferro_plot_scripts_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    setenv("FERRO_SCRIPTS_DIR", dir_.c_str(), 1);
  }
  void TearDown() override {
    unsetenv("FERRO_SCRIPTS_DIR");
    fs::remove_all(dir_);
  }
  void WriteScript(const std::string& name, const std::string& body) const { std::ofstream(dir_ / name) << body; }
  static std::string Read(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  fs::path dir_;
};

TEST_F(PlotScripts, TheScriptsFolderComesFromTheEnvironment) { EXPECT_EQ(PlotScriptsDir(), dir_.string()); }

TEST_F(PlotScripts, ArgumentsReachTheScriptVerbatim) {
  // A shell command line with '…' quoting (how the plots were started before) splits the first
  // of these at its quote and expands nothing else; the script must see all three unchanged.
  WriteScript("echo_args.py",
              "import sys\n"
              "open(sys.argv[1] + '/args.txt', 'w').write('\\n'.join(sys.argv[2:]))\n");
  const fs::path out = dir_ / "it's a $HOME folder";
  fs::create_directories(out);
  ASSERT_TRUE(RunPlotScript({"echo_args.py", {out.string(), "two words", "`date`"}, "nothing"}));
  EXPECT_EQ(Read(out / "args.txt"), "two words\n`date`");
}

TEST_F(PlotScripts, AFailingScriptIsAWarningWithItsExitCode) {
  WriteScript("fails.py", "import sys\nsys.exit(3)\n");
  ::testing::internal::CaptureStderr();
  EXPECT_FALSE(RunPlotScript({"fails.py", {}, "the CSV results are complete"}));
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("warning: the plots were not made"), std::string::npos) << err;
  EXPECT_NE(err.find("fails.py exit code 3"), std::string::npos) << err;
  EXPECT_NE(err.find("the CSV results are complete"), std::string::npos) << err;
}

TEST_F(PlotScripts, AMissingScriptIsAWarningNotAnException) {
  ::testing::internal::CaptureStderr();
  EXPECT_FALSE(RunPlotScript({"no_such_script.py", {}, "the JSON results are complete"}));
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("no_such_script.py"), std::string::npos) << err;
  EXPECT_NE(err.find("the JSON results are complete"), std::string::npos) << err;
}

}  // namespace
}  // namespace ferro::results
