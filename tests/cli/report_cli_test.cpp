// `ferro report DIR` end to end: the page of a short Manchester run rendered by headless
// Chromium as a person's browser would (its DOM holds the run, EN 14363 and EN 12299 tables and
// the model echo, every plot of the folder is an image that decoded, the N_MV shown is
// summary.json's and the short record is flagged), the broken-image probe seen to catch a
// broken image, and bad folders with exit code 2. Skipped, with a message, when chromium is not
// installed (scripts/setup.sh installs it, so CI runs it).

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../common/run_ferro.h"

namespace {

namespace fs = std::filesystem;
using ferro::test::RunFerro;
using ferro::test::RunResult;
using ferro::test::RunShell;

bool HaveChromium() { return RunShell("command -v chromium").exit_code == 0; }

std::string Out(const std::string& name) {
  const fs::path p = fs::path(FERRO_BINARY_DIR) / "test-output" / name;
  fs::remove_all(p);
  return p.string();
}

std::string Read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/* `page` with a script that, after the load event, writes on <body> the number of images and of
   those that did not decode (complete with a natural width > 0); then Chromium's DOM of it. */
std::string RenderedDom(const fs::path& page, const fs::path& probe) {
  std::string html = Read(page);
  const std::string script =
      "<script>window.addEventListener('load', () => { const imgs = Array.from(document.images);"
      " document.body.setAttribute('data-images', imgs.length);"
      " document.body.setAttribute('data-broken', imgs.filter(i => !(i.complete && i.naturalWidth > 0)).length);"
      " });</script>";
  const size_t end = html.rfind("</body>");
  html.insert(end == std::string::npos ? html.size() : end, script);
  std::ofstream(probe, std::ios::binary) << html;
  return RunShell(fmt::format("chromium --headless --disable-gpu --no-sandbox --virtual-time-budget=10000 --dump-dom "
                              "'file://{}'",
                              fs::absolute(probe).string()))
      .output;
}

size_t Count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + what.size())) ++n;
  return n;
}

TEST(ReportCli, PageOfARunRendersInChromiumWithItsTablesAndEveryPlot) {
  if (!HaveChromium()) GTEST_SKIP() << "chromium is not installed (scripts/setup.sh installs it)";
  const std::string out = Out("report-mv1");
  const std::string run = std::string(FERRO_EXAMPLES_DIR) + "/manchester-vehicle1/run.yaml";
  // 7 s: 6 s after skip_time, one 5 s comfort block (a partial period, to be flagged).
  const RunResult r = RunFerro("run " + run + " --out " + out + " --track rigid --quiet --set run.duration=7");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const RunResult rep = RunFerro("report " + out);
  ASSERT_EQ(rep.exit_code, 0) << rep.output;
  int pngs = 0;
  for (const auto& e : fs::directory_iterator(out)) pngs += e.path().extension() == ".png" ? 1 : 0;
  ASSERT_GT(pngs, 0) << "no plots were made: " << rep.output;

  const std::string dom = RenderedDom(fs::path(out) / "report.html", fs::path(out) / "report-probe.html");
  ASSERT_FALSE(dom.empty()) << "chromium printed no DOM";
  for (const char* id :
       {"run-rigid", "hunting-rigid", "en14363-wheels-rigid", "en14363-axles-rigid", "en14363-stability-rigid",
        "en14363-accelerations-rigid", "en12299-rigid", "track-loading-rigid", "plots", "model-echo"})
    EXPECT_NE(dom.find(fmt::format("id=\"{}\"", id)), std::string::npos) << id;
  EXPECT_NE(dom.find(fmt::format("data-images=\"{}\"", pngs)), std::string::npos) << "expected " << pngs << " images";
  EXPECT_NE(dom.find("data-broken=\"0\""), std::string::npos);
  // 8 wheels and 4 axles (track shift force, and stability by ΣY and by ÿ+), every check of this
  // straight-track run passing.
  EXPECT_EQ(Count(dom, "<td>bogie_front.wheelset_front.left</td>"), 2u);  // the EN 14363 and track-loading tables
  EXPECT_EQ(Count(dom, "class=\"fail\""), 0u);
  EXPECT_GE(Count(dom, "class=\"pass\""), 8u * 5u + 4u + 4u * 2u);
  // The N_MV on the page is summary.json's; the short record is said.
  const auto summary = nlohmann::json::parse(Read(fs::path(out) / "rigid" / "summary.json"));
  const double n_mv = summary["en12299"]["points"]["centre"]["n_mv"].get<double>();
  EXPECT_NE(dom.find(fmt::format("<td>centre</td><td>{:.3f}</td>", n_mv)), std::string::npos) << n_mv;
  EXPECT_NE(dom.find("Short record"), std::string::npos);
  EXPECT_NE(dom.find("manchester-vehicle1-on-the-validation-track"), std::string::npos);

  // The probe catches a broken image: the same page with one image's data cut.
  std::string broken = Read(fs::path(out) / "report.html");
  const size_t at = broken.find("base64,");
  ASSERT_NE(at, std::string::npos);
  broken.replace(at + 7, 200, "AAAA");
  std::ofstream(fs::path(out) / "report-broken.html", std::ios::binary) << broken;
  const std::string broken_dom =
      RenderedDom(fs::path(out) / "report-broken.html", fs::path(out) / "report-broken-probe.html");
  EXPECT_NE(broken_dom.find("data-broken=\"1\""), std::string::npos);
}

TEST(ReportCli, PageOfACurvingRunOnBothTracksHasItsCurvingAndTrackLoadingTables) {
  // Manchester vehicle 1 placed on the arc of the R = 1000 m curve (s = 250 m: every wheelset on
  // it), 1.2 s on rigid and on FE track, the first 0.5 s omitted: the curving tables and, on the
  // FE track, the rail-seat and foundation loads must be on the page with summary.json's values.
  if (!HaveChromium()) GTEST_SKIP() << "chromium is not installed (scripts/setup.sh installs it)";
  const std::string out = Out("report-curve-both");
  const std::string run = std::string(FERRO_EXAMPLES_DIR) + "/realistic-track/manchester-vehicle1.yaml";
  const RunResult r = RunFerro("run " + run + " --out " + out +
                               " --track both --quiet --no-plots --set run.start_s=250 --set run.duration=1.2"
                               " --set run.skip_time=0.5");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const RunResult rep = RunFerro("report " + out + " --no-plots");
  ASSERT_EQ(rep.exit_code, 0) << rep.output;
  const std::string dom = RenderedDom(fs::path(out) / "report.html", fs::path(out) / "report-probe.html");
  ASSERT_FALSE(dom.empty()) << "chromium printed no DOM";
  for (const char* id :
       {"curving-wheelsets-rigid", "curving-wheels-rigid", "curving-wheelsets-flexible", "curving-wheels-flexible",
        "track-loading-rigid", "track-loading-flexible", "en14363-stability-flexible"})
    EXPECT_NE(dom.find(fmt::format("id=\"{}\"", id)), std::string::npos) << id;
  // The leading outer wheel's largest rail-seat load on the page is summary.json's (kN, 2 decimals).
  const auto summary = nlohmann::json::parse(Read(fs::path(out) / "flexible" / "summary.json"));
  const double seat = summary["track_loading"]["wheels"]["bogie_front.wheelset_front.right"]["max_pad_vertical_N"];
  EXPECT_GT(seat, 1e3);
  EXPECT_NE(dom.find(fmt::format("<td>{:.2f}</td>", 1e-3 * seat)), std::string::npos) << seat;
  ASSERT_TRUE(summary["curving"]["evaluated"].get<bool>()) << summary["curving"].dump();
}

TEST(ReportCli, AFolderWithoutRunOutputIsBadInput) {
  const std::string empty = Out("report-empty");
  fs::create_directories(empty);
  const RunResult r = RunFerro("report " + empty + " --no-plots");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(empty + ": error: report: no run output"), std::string::npos) << r.output;
  const RunResult missing = RunFerro("report " + empty + "/nope --no-plots");
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  // A summary that is not JSON is named with the parser's line and column.
  fs::create_directories(fs::path(empty) / "rigid");
  std::ofstream(fs::path(empty) / "rigid" / "summary.json") << "{\n  \"track\": rigid\n}\n";
  const RunResult bad = RunFerro("report " + empty + " --no-plots");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("rigid/summary.json: error: summary: not valid JSON"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("line 2, column"), std::string::npos) << bad.output;
}

}  // namespace
