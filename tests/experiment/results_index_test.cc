#include "experiment/results_index.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace odori {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

TEST(ResultsIndexTest, OneRowPerFinishedRunWithPeakRatios) {
  const fs::path root = fs::temp_directory_path() / ("odori_index_test_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root / "b_run" / "plots");
  fs::create_directories(root / "a_run");
  fs::create_directories(root / "c_run.tmp-123");  // unfinished: no summary
  std::ofstream(root / "a_run" / "summary.json") << R"({"verdict": "pass", "expect": "pass",
    "fit": {"rms_error_rad": 0.01234},
    "limits": {"J0": {"angle": 0.5, "velocity": 0.99, "acceleration": null, "torque": 0.2},
               "J1": {"angle": 0.7, "velocity": 0.25, "acceleration": null, "torque": 0.9},
               "collision": {"min_distance_m": 0.01234, "margin_m": 0.01, "met": true}},
    "replay": {"completed": true, "stop": null, "error_ratio": {"J0": 0.1, "J1": 0.3}}})";
  std::ofstream(root / "a_run" / "contact_sheet.png") << "png";
  std::ofstream(root / "b_run" / "summary.json") << R"({"verdict": "fail", "expect": "fail",
    "fit": {"rms_error_rad": 0.1}, "limits": {"J0": {"angle": 1.2, "velocity": 1.5, "acceleration": null, "torque": null},
               "collision": {"min_distance_m": -0.004, "margin_m": null, "met": true}},
    "replay": {"completed": false, "stop": {"time_s": 1.235, "joint": "J0"}, "error_ratio": {"J0": 1.01}}})";
  std::ofstream(root / "b_run" / "plots" / "RARM_JOINT0.png") << "png";

  const std::string md = ResultsIndexMarkdown(root.string());
  EXPECT_THAT(md, HasSubstr("| [a_run](a_run/) | pass | **pass** | 0.0123 | 0.700 | 0.990 | — | 0.900 | 12.3 "
                            "(≥ 10.0) | 0.300 | none | "
                            "[![a_run](a_run/contact_sheet.png)](a_run/) |"));
  EXPECT_THAT(md, HasSubstr("| [b_run](b_run/) | fail | **fail** | 0.1000 | 1.200 | 1.500 | — | — | -4.0 | "
                            "1.010 | J0 at 1.235 s | "
                            "[![b_run](b_run/plots/RARM_JOINT0.png)](b_run/) |"));
  EXPECT_THAT(md, Not(HasSubstr("c_run")));
  EXPECT_LT(md.find("a_run"), md.find("b_run"));

  const std::string written = WriteResultsIndex(root.string());
  std::ifstream in(written);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, md);
  // a self-contact stop names both links
  fs::create_directories(root / "d_run");
  std::ofstream(root / "d_run" / "summary.json") << R"({"verdict": "fail", "expect": "fail",
    "replay": {"completed": false, "stop": {"time_s": 6.412, "joint": "", "reason": "self-contact",
               "body1": "RARM_LINK5", "body2": "LARM_LINK5"}, "error_ratio": {}}})";
  EXPECT_THAT(ResultsIndexMarkdown(root.string()),
              HasSubstr("| self-contact RARM_LINK5–LARM_LINK5 at 6.412 s |"));
  fs::remove_all(root);
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Two finished runs (one with report.html and a contact sheet, one with only
// a plot and a strange name), one unreadable and one unfinished.
fs::path MakeResultsParent(const std::string& tag) {
  const fs::path root =
      fs::temp_directory_path() / ("odori_index_html_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root / "a_run");
  fs::create_directories(root / "b <&\"run" / "plots");
  fs::create_directories(root / "c_broken");
  fs::create_directories(root / "d_run.tmp-123");
  std::ofstream(root / "a_run" / "summary.json") << R"({"verdict": "pass", "expect": "pass",
    "fit": {"rms_error_rad": 0.01234},
    "limits": {"J0": {"angle": 0.5, "velocity": 0.99, "acceleration": null, "torque": 0.2},
               "collision": {"min_distance_m": 0.01234, "margin_m": 0.01, "met": true}},
    "replay": {"completed": true, "stop": null, "error_ratio": {"J0": 0.1}}})";
  std::ofstream(root / "a_run" / "contact_sheet.png") << "png";
  std::ofstream(root / "a_run" / "report.html") << "<!DOCTYPE html>";
  std::ofstream(root / "b <&\"run" / "summary.json") << R"({"verdict": "fail", "expect": "<b>fail</b>",
    "limits": {"J0": {"angle": 1.2, "velocity": null, "acceleration": null, "torque": null}},
    "replay": {"completed": false, "stop": {"time_s": 6.412, "joint": "", "reason": "self-contact",
               "body1": "RARM_LINK5", "body2": "LARM_<LINK5>"}, "error_ratio": {}}})";
  std::ofstream(root / "b <&\"run" / "plots" / "J0.png") << "png";
  std::ofstream(root / "c_broken" / "summary.json") << "[1, 2";
  return root;
}

TEST(ResultsIndexHtmlTest, OneSortableRowPerFinishedRun) {
  const fs::path root = MakeResultsParent("rows");
  const std::string page = ResultsIndexHtml(root.string());
  EXPECT_THAT(page, HasSubstr("<title>odori results</title>"));
  EXPECT_THAT(
      page,
      HasSubstr("<table class=\"sortable\" id=\"runs\">\n<thead><tr><th>thumbnail</th><th>experiment</th>"
                "<th>expect</th><th>verdict</th><th data-sort=\"num\">RMS error [rad]</th>"
                "<th data-sort=\"num\">angle</th>"));
  EXPECT_THAT(page, HasSubstr("addEventListener(\"click\""));
  // a_run: its report, its contact sheet, the figures of index.md with sort keys
  EXPECT_THAT(
      page,
      HasSubstr("<tr><td><a href=\"a_run/report.html\"><img class=\"thumb\" src=\"a_run/contact_sheet.png\" "
                "alt=\"a_run\"></a></td><td data-v=\"a_run\"><a href=\"a_run/report.html\">a_run</a></td>"
                "<td>pass</td><td data-v=\"pass\"><span class=\"badge pass\">pass</span></td>"
                "<td class=\"n\" data-v=\"0.01234\">0.0123</td><td class=\"n ok\" data-v=\"0.5\">"));
  EXPECT_THAT(
      page, HasSubstr("<td class=\"n near\" data-v=\"0.99\"><span class=\"bar\"><span style=\"width:99.0%\">"
                      "</span></span>0.990</td><td class=\"n off\" data-v=\"\">—</td>"));
  EXPECT_THAT(page, HasSubstr("<td class=\"n\" data-v=\"12.34\">12.3 (≥ 10.0)</td>"));
  EXPECT_THAT(page, HasSubstr("<td>none</td></tr>"));
  // b: no report (links the folder), the plot as thumbnail, every string escaped, names percent-encoded
  EXPECT_THAT(
      page,
      HasSubstr("<a href=\"b%20%3C%26%22run/\"><img class=\"thumb\" src=\"b%20%3C%26%22run/plots/J0.png\" "
                "alt=\"b &lt;&amp;&quot;run\"></a>"));
  EXPECT_THAT(page, HasSubstr("<td>&lt;b&gt;fail&lt;/b&gt;</td>"));
  EXPECT_THAT(page, HasSubstr("<td class=\"n over\" data-v=\"1.2\">"));
  EXPECT_THAT(page, HasSubstr("<td>self-contact RARM_LINK5–LARM_&lt;LINK5&gt; at 6.412 s</td></tr>"));
  EXPECT_THAT(page, Not(HasSubstr("<b>")));
  // c: unreadable, still a full row of 12 cells; d: unfinished, left out
  const size_t c = page.find("<td data-v=\"c_broken\">");
  ASSERT_NE(c, std::string::npos);
  const std::string c_row = page.substr(page.rfind("<tr>", c), page.find("</tr>", c) - page.rfind("<tr>", c));
  EXPECT_THAT(c_row, HasSubstr("unreadable summary.json"));
  size_t cells = 0;
  for (size_t at = c_row.find("<td"); at != std::string::npos; at = c_row.find("<td", at + 1)) ++cells;
  EXPECT_EQ(cells, 12u);
  EXPECT_THAT(page, Not(HasSubstr("d_run")));
  // rows in directory order, as in index.md
  EXPECT_LT(page.find("a_run"), page.find("b%20"));
  EXPECT_LT(page.find("b%20"), page.find("c_broken"));
  fs::remove_all(root);
}

TEST(ResultsIndexHtmlTest, SweepPageHasTitleHeatmapCsvAndFailedCells) {
  const fs::path root = MakeResultsParent("sweep");
  std::ofstream(root / "heatmap.png") << "png";
  std::ofstream(root / "sweep.csv") << "cell\n";
  IndexPage page;
  page.title = "odori sweep <velocity>";
  page.heatmap_png = "heatmap.png";
  page.csv = "sweep.csv";
  page.failed_cells = {{"v=0.5 & a=3", "bad input: <config>"}, {"v=0.6", "internal error"}};
  const std::string text = ResultsIndexHtml(root.string(), page);
  EXPECT_THAT(text, HasSubstr("<title>odori sweep &lt;velocity&gt;</title>"));
  EXPECT_THAT(text, HasSubstr("<h1>odori sweep &lt;velocity&gt;</h1>"));
  EXPECT_THAT(text, HasSubstr("<a href=\"sweep.csv\">sweep.csv</a>"));
  EXPECT_THAT(text, HasSubstr("<img src=\"heatmap.png\" alt=\"heatmap\""));
  EXPECT_THAT(text, HasSubstr("<tr><td>v=0.5 &amp; a=3</td><td>bad input: &lt;config&gt;</td></tr>\n"
                              "<tr><td>v=0.6</td><td>internal error</td></tr>"));
  // a heatmap or CSV that is not there is left out, never a broken image
  page.heatmap_png = "missing.png";
  page.csv = "missing.csv";
  const std::string without = ResultsIndexHtml(root.string(), page);
  EXPECT_THAT(without, Not(HasSubstr("missing.png")));
  EXPECT_THAT(without, Not(HasSubstr("missing.csv")));
  EXPECT_THAT(without, Not(HasSubstr("id=\"heatmap\"")));
  fs::remove_all(root);
}

TEST(ResultsIndexHtmlTest, EmptyParentAndDeterministicFile) {
  const fs::path root = fs::temp_directory_path() / ("odori_index_html_empty_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  IndexPage page;
  page.failed_cells = {{"only", "crashed"}};
  const std::string empty = ResultsIndexHtml(root.string(), page);
  EXPECT_THAT(empty, HasSubstr("No finished runs here yet."));
  EXPECT_THAT(empty, Not(HasSubstr("<table class=\"sortable\"")));
  EXPECT_THAT(empty, HasSubstr("<tr><td>only</td><td>crashed</td></tr>"));
  fs::remove_all(root);

  const fs::path parent = MakeResultsParent("bytes");
  const std::string first = ReadFile(WriteResultsIndexHtml(parent.string()));
  const std::string second = ReadFile(WriteResultsIndexHtml(parent.string()));
  EXPECT_EQ(first, second);
  EXPECT_EQ(first, ResultsIndexHtml(parent.string()));
  EXPECT_EQ(WriteResultsIndexHtml(parent.string()), (parent / "index.html").string());
  EXPECT_FALSE(fs::exists(parent / (".index.html.tmp-" + std::to_string(::getpid()))));
  fs::remove_all(parent);
}

}  // namespace
}  // namespace odori
