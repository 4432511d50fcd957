// The HTML report of a run folder (results/run_report.h) from a hand-written summary.json: a failing
// check becomes a "fail" cell and is counted, text is escaped, a missing plot folder gives a
// page without images; base64 against RFC 4648's test vectors.

#include "results/run_report.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "common/error.h"

namespace ferro::results {
namespace {

namespace fs = std::filesystem;

TEST(Base64, MatchesTheRfc4648TestVectors) {
  EXPECT_EQ(Base64(""), "");
  EXPECT_EQ(Base64("f"), "Zg==");
  EXPECT_EQ(Base64("fo"), "Zm8=");
  EXPECT_EQ(Base64("foo"), "Zm9v");
  EXPECT_EQ(Base64("foob"), "Zm9vYg==");
  EXPECT_EQ(Base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(Base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(Base64(std::string("\xff\x00\x80", 3)), "/wCA");
}

TEST(EscapeHtml, EscapesTheFiveSpecialCharacters) { EXPECT_EQ(EscapeHtml("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&#39;"); }

TEST(RunReport, AFailingCheckIsAFailCellAndIsCounted) {
  const fs::path dir = fs::path(FERRO_BINARY_DIR) / "test_scratch" / "run_report";
  fs::remove_all(dir);
  fs::create_directories(dir / "rigid");
  std::ofstream(dir / "rigid" / "summary.json") << R"({
    "completed": true, "speed_kmh": 90, "t_end": 10, "wheelsets": {},
    "en14363": {"evaluated": true, "all_pass": false, "section": {"t_start_s": 1, "t_end_s": 10, "length_m": 225},
      "wheels": {"ws<1>.left": {"Y_over_Q_2m": {"max_abs": 0.91, "limit": 0.8, "pass": false},
                                "Y_qst_N": {"value": 1e3, "limit": 6e4, "pass": true},
                                "Q_qst_N": {"value": 6e4, "limit": 1.45e5, "pass": true},
                                "Q_max_N": {"value": 7e4, "limit": 1.5e5, "pass": true},
                                "unloading_dQ_over_Q": {"value": 0.1, "limit": 0.6, "pass": true}}},
      "axles": {}, "carbody": {}, "bogie_frames": {}, "limits": {}, "notes": ["a <note>"]},
    "en12299": {"note": "no car body: not evaluated"}})";
  const RunReportInfo info = WriteRunReport(dir.string());
  EXPECT_EQ(info.tracks, 1);
  EXPECT_EQ(info.images, 0);
  EXPECT_EQ(info.failed_checks, 1);
  std::ifstream in(info.path);
  std::stringstream page;
  page << in.rdbuf();
  const std::string html = page.str();
  EXPECT_NE(html.find("<td>ws&lt;1&gt;.left</td><td>0.910</td><td>0.80</td><td class=\"fail\">FAIL</td>"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("<li>a &lt;note&gt;</li>"), std::string::npos);
  EXPECT_NE(html.find("no car body: not evaluated"), std::string::npos);
  EXPECT_THROW(WriteRunReport((dir / "rigid" / "nothing").string()), InputError);
}

}  // namespace
}  // namespace ferro::results
