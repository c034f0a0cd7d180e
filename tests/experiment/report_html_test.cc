#include "experiment/report_html.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>

#include "experiment/html_text.h"

namespace odori {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::ThrowsMessage;

// A summary in the shape summary.cc writes (odori-summary/1), cut down to
// two joints and two collision pairs; `stop` is the replay.stop value.
std::string Summary(const std::string& stop, const std::string& name = "demo") {
  return R"({"format": "odori-summary/1", "name": ")" + name + R"(", "description": "two joints",
  "expect": "pass", "verdict": "fail", "reasons": ["servo stop: J1 tracking error > threshold"], "clip": "builtin:demo",
  "fit": {"solver": "ceres", "rms_error_rad": 0.0209, "max_error_rad": 0.1, "knot_period_s": 0.05, "control_points": 203},
  "limits": {"J0": {"angle": 0.5, "velocity": 0.95, "acceleration": null, "torque": 0.2},
             "J1": {"angle": 0.7, "velocity": 1.2, "acceleration": null, "torque": 0.9},
             "collision": {"min_distance_m": 0.0123, "margin_m": 0.01, "pair": "palm|palm", "time_s": 6.415, "met": true}},
  "certificate": {"all_met": false, "tolerance": 1e-09, "violations": [{"subject": "J1", "kind": "velocity", "peak": 1.2, "limit": 1.0, "ratio": 1.2, "time_s": 1.0,
      "text": "J1 velocity 1.2x limit at t=1.000 s"}],
    "joints": {
      "J0": {"angle": {"peak": 0.5, "limit": 1.0, "ratio": 0.5, "time_s": 1.0, "met": true}, "angle_margin_rad": 0.5,
             "velocity": {"peak": 0.95, "limit": 1.0, "ratio": 0.95, "time_s": 2.0, "met": true},
             "acceleration": null,
             "torque": {"peak": 2.0, "limit": 10.0, "ratio": 0.2, "time_s": 3.0, "met": true}},
      "J1": {"angle": {"peak": 0.7, "limit": 1.0, "ratio": 0.7, "time_s": 1.0, "met": true}, "angle_margin_rad": 0.3,
             "velocity": {"peak": 1.2, "limit": 1.0, "ratio": 1.2, "time_s": 1.0, "met": false},
             "acceleration": null,
             "torque": {"peak": 9.0, "limit": 10.0, "ratio": 0.9, "time_s": 3.0, "met": true}}},
    "collision": {"min_distance_m": 0.0123, "margin_m": 0.01, "pair": "palm|palm", "time_s": 6.415, "met": true,
      "pairs": [{"pair": "chest|arm", "body1": "CHEST", "body2": "ARM", "min_distance_m": 0.05, "time_s": 2.0,
                 "between_samples_bound_m": 0.049, "met": true},
                {"pair": "palm|palm", "body1": "LARM_LINK5", "body2": "RARM_LINK5", "min_distance_m": 0.0123,
                 "time_s": 6.415, "between_samples_bound_m": 0.012, "met": true}]}},
  "replay": {"completed": false, "stop": )" +
         stop + R"(, "simulated_s": 3.405,
    "max_tracking_error_rad": {"J0": 0.01, "J1": 0.0712}, "threshold_rad": {"J0": 0.05, "J1": 0.0485},
    "error_ratio": {"J0": 0.2, "J1": 1.468}},
  "timings_s": {"retarget": 0.1, "fit": 2.0, "refine": 1.0, "replay": 0.5, "render": 0.4, "report": 1.0,
                "total": 5.0, "refine_levels": [0.25, 0.75]}})";
}

const std::string kServoStop =
    R"({"time_s": 3.405, "joint": "J1", "error_rad": 0.0712, "threshold_rad": 0.0485, "reason": "tracking error", "body1": "", "body2": ""})";
const std::string kSelfContact =
    R"({"time_s": 6.412, "joint": "", "error_rad": 0.0, "threshold_rad": 0.0, "reason": "self-contact", "body1": "RARM_LINK5", "body2": "LARM_LINK5"})";

ReportFiles AllFiles() {
  ReportFiles files;
  files.video = true;
  files.contact_sheet = true;
  files.plots = {"plots/J0.png", "plots/J1.png"};
  files.links = {"summary.json", "spline.json"};
  return files;
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// A scratch directory removed at the end of the test.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& tag)
      : path_(fs::temp_directory_path() / ("odori_report_html_" + tag + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScratchDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

TEST(HtmlEscapeTest, ReplacesTheFiveMarkupCharacters) {
  EXPECT_EQ(html::Escape(R"(<a href="x">Tom & Jerry's</a>)"),
            "&lt;a href=&quot;x&quot;&gt;Tom &amp; Jerry&#39;s&lt;/a&gt;");
  EXPECT_EQ(html::Escape("RARM_JOINT0 — 1.0 ≥ 0.9"), "RARM_JOINT0 — 1.0 ≥ 0.9");  // UTF-8 passes through
}

TEST(HtmlEscapeTest, UrlPathEncodesAllButUnreservedAndSlash) {
  EXPECT_EQ(html::UrlPath("sweep/cell a#1/report.html"), "sweep/cell%20a%231/report.html");
  EXPECT_EQ(html::UrlPath("100%\"<é"), "100%25%22%3C%C3%A9");
}

TEST(ReportHtmlTest, EveryStringFromTheSummaryIsEscaped) {
  std::string summary = Summary(kServoStop, "<script>alert(1)</script>");
  const std::string reason = R"("servo stop: J1 tracking error > threshold")";
  summary.replace(summary.find(reason), reason.size(), R"("<img src=x onerror=alert(2)> & more")");
  const std::string page = ReportHtml(summary, AllFiles());
  EXPECT_THAT(page, Not(HasSubstr("<script>alert")));
  EXPECT_THAT(page, Not(HasSubstr("<img src=x")));
  EXPECT_THAT(page, HasSubstr("<h1>&lt;script&gt;alert(1)&lt;/script&gt; <span class=\"badge fail\""));
  EXPECT_THAT(page, HasSubstr("<li>&lt;img src=x onerror=alert(2)&gt; &amp; more</li>"));
}

TEST(ReportHtmlTest, CertificateRowsHaveRatioBarsAndTooltips) {
  const std::string page = ReportHtml(Summary(kServoStop), AllFiles());
  // J0: below 0.9 green, from 0.9 amber, acceleration off
  EXPECT_THAT(
      page,
      HasSubstr("<tr><td>J0</td><td class=\"n ok\" data-v=\"0.5\" title=\"peak 0.5000 rad, limit 1.0000 rad, "
                "at t = 1.000 s\"><span class=\"bar\"><span style=\"width:50.0%\"></span></span>0.500</td>"
                "<td class=\"n near\" data-v=\"0.95\" title=\"peak 0.9500 rad/s, limit 1.0000 rad/s, at t = "
                "2.000 s\"><span class=\"bar\"><span style=\"width:95.0%\"></span></span>0.950</td>"
                "<td class=\"n off\" data-v=\"\">—</td>"));
  // J1: the velocity not met is red with a full bar; the stopped joint's row is marked
  EXPECT_THAT(page, HasSubstr("<tr class=\"stopped\"><td>J1</td>"));
  EXPECT_THAT(
      page,
      HasSubstr("<td class=\"n over\" data-v=\"1.2\" title=\"peak 1.2000 rad/s, limit 1.0000 rad/s, at t = "
                "1.000 s\"><span class=\"bar\"><span style=\"width:100.0%\"></span></span>1.200</td>"));
  EXPECT_THAT(page, HasSubstr("title=\"peak 9.0000 N·m, limit 10.0000 N·m, at t = 3.000 s\""));
  // tracking: max error over threshold
  EXPECT_THAT(
      page,
      HasSubstr(
          "<td class=\"n over\" data-v=\"1.468\" title=\"max error 0.0712 rad, threshold 0.0485 rad\">"));
  EXPECT_THAT(page, HasSubstr("<li>J1 velocity 1.2x limit at t=1.000 s</li>"));
  // the servo stop, in the figures
  EXPECT_THAT(
      page,
      HasSubstr("<tr><th>stop</th><td>servo stop: J1 tracking error 0.0712 rad &gt; threshold 0.0485 rad at "
                "t = 3.405 s</td></tr>"));
}

TEST(ReportHtmlTest, CollisionPairsShowDistanceAgainstMarginAndTheSelfContact) {
  const std::string page = ReportHtml(Summary(kSelfContact), AllFiles());
  EXPECT_THAT(page,
              HasSubstr("<tr><th>stop</th><td>self-contact RARM_LINK5–LARM_LINK5 at t = 6.412 s</td></tr>"));
  // the pair of the contact is marked whatever the order of its links; ratio = margin/distance
  EXPECT_THAT(
      page, HasSubstr("<tr class=\"stopped\"><td>palm|palm</td><td>LARM_LINK5–RARM_LINK5</td>"
                      "<td class=\"n\" data-v=\"12.3\">12.3</td><td class=\"n ok\" data-v=\"0.81300813\">"));
  EXPECT_THAT(
      page,
      HasSubstr("<tr><td>chest|arm</td><td>CHEST–ARM</td><td class=\"n\" data-v=\"50\">50.0</td>"
                "<td class=\"n ok\" data-v=\"0.2\"><span class=\"bar\"><span style=\"width:20.0%\"></span>"
                "</span>0.200</td><td class=\"n\" data-v=\"2\">2.000</td><td class=\"n\" data-v=\"49\">49.0"
                "</td><td>yes</td></tr>"));
  EXPECT_THAT(page, HasSubstr("Closest pair palm|palm at 12.3 mm, t = 6.415 s. Margin 10.0 mm"));
  // no joint row is marked for a self-contact
  EXPECT_THAT(page, Not(HasSubstr("<tr class=\"stopped\"><td>J")));
}

TEST(ReportHtmlTest, CollisionLimitOffShowsDistancesWithoutRatio) {
  std::string summary = Summary(kSelfContact);
  const std::string margin = R"("margin_m": 0.01, "pair": "palm|palm", "time_s": 6.415, "met": true,
      "pairs")";
  summary.replace(summary.find(margin), margin.size(),
                  R"("margin_m": null, "pair": "palm|palm", "time_s": 6.415, "met": true,
      "pairs")");
  const std::string page = ReportHtml(summary, AllFiles());
  EXPECT_THAT(page, HasSubstr("The collision limit is off"));
  EXPECT_THAT(page,
              HasSubstr("<td class=\"n\" data-v=\"12.3\">12.3</td><td class=\"n off\" data-v=\"\">—</td>"));
}

TEST(ReportHtmlTest, TimingsPerStageWithShareOfTotal) {
  const std::string page = ReportHtml(Summary(kServoStop), AllFiles());
  EXPECT_THAT(
      page,
      HasSubstr("<tr><td>fit</td><td class=\"n\">2.000</td><td class=\"n ok\"><span class=\"bar\"><span "
                "style=\"width:40.0%\"></span></span>40.0 %</td></tr>"));
  EXPECT_THAT(page, HasSubstr("<tr><td>refine level 2</td><td class=\"n\">0.750</td>"));
  EXPECT_THAT(page, HasSubstr("<tr><td>total</td><td class=\"n\">5.000</td>"));
  // stages in the summary's order, total last
  EXPECT_LT(page.find("<td>retarget</td>"), page.find("<td>fit</td>"));
  EXPECT_LT(page.find("<td>refine</td>"), page.find("<td>refine level 1</td>"));
  EXPECT_LT(page.find("<td>refine level 2</td>"), page.find("<td>replay</td>"));
  EXPECT_LT(page.find("<td>report</td>"), page.find("<td>total</td>"));
}

TEST(ReportHtmlTest, MediaOnlyWhenPresent) {
  const std::string with = ReportHtml(Summary(kServoStop), AllFiles());
  EXPECT_THAT(
      with,
      HasSubstr("<video id=\"video\" src=\"video.mp4\" controls muted loop playsinline preload=\"auto\">"));
  EXPECT_THAT(with, HasSubstr("<img class=\"sheet\" src=\"contact_sheet.png\""));
  EXPECT_THAT(with, HasSubstr("<img src=\"plots/J0.png\" alt=\"J0\">"));
  EXPECT_THAT(with, HasSubstr("<a href=\"spline.json\">spline.json</a>"));

  const std::string without = ReportHtml(Summary(kServoStop), ReportFiles{});
  EXPECT_THAT(without, Not(HasSubstr("<video")));
  EXPECT_THAT(without, Not(HasSubstr("<img")));
  EXPECT_THAT(without, Not(HasSubstr("video.mp4")));
  EXPECT_THAT(without, Not(HasSubstr("contact_sheet.png")));
  EXPECT_THAT(without, Not(HasSubstr("plots/")));
  EXPECT_THAT(without, Not(HasSubstr("href=\"")));
  EXPECT_THAT(without, HasSubstr("Not rendered"));
  EXPECT_THAT(without, HasSubstr("No plots."));
}

TEST(ReportHtmlTest, WrittenPageLinksOnlyFilesThatExist) {
  ScratchDir scratch("links");
  const fs::path& dir = scratch.path();
  std::ofstream(dir / "summary.json") << Summary(kServoStop);
  std::ofstream(dir / "spline.json") << "{}";
  fs::create_directories(dir / "plots");
  std::ofstream(dir / "plots" / "J 1#.png") << "png";  // a name to percent-encode
  std::ofstream(dir / "plots" / "notes.txt") << "not a plot";

  const ReportFiles files = FindReportFiles(dir.string());
  EXPECT_FALSE(files.video);
  EXPECT_FALSE(files.contact_sheet);
  EXPECT_EQ(files.plots, std::vector<std::string>({"plots/J 1#.png"}));
  EXPECT_EQ(files.links, std::vector<std::string>({"summary.json", "spline.json"}));

  // every src and href of the written page resolves to a file here
  const std::string page = ReadFile(WriteReportHtml(dir.string()));
  const std::regex reference(R"re((?:src|href)="([^"]*)")re");
  int references = 0;
  for (auto it = std::sregex_iterator(page.begin(), page.end(), reference); it != std::sregex_iterator();
       ++it) {
    std::string target = (*it)[1].str();
    for (size_t at = target.find('%'); at != std::string::npos; at = target.find('%', at + 1))
      target.replace(at, 3, 1, static_cast<char>(std::stoi(target.substr(at + 1, 2), nullptr, 16)));
    EXPECT_TRUE(fs::is_regular_file(dir / target)) << target;
    ++references;
  }
  EXPECT_EQ(references, 4);  // the plot (link and image) and the two data files
  EXPECT_THAT(page, HasSubstr("src=\"plots/J%201%23.png\""));
  EXPECT_FALSE(fs::exists(dir / (".report.html.tmp-" + std::to_string(::getpid()))));
}

TEST(ReportHtmlTest, SameInputSameBytes) {
  EXPECT_EQ(ReportHtml(Summary(kSelfContact), AllFiles()), ReportHtml(Summary(kSelfContact), AllFiles()));
  ScratchDir scratch("bytes");
  std::ofstream(scratch.path() / "summary.json") << Summary(kServoStop);
  const std::string first = ReadFile(WriteReportHtml(scratch.path().string()));
  const std::string second = ReadFile(WriteReportHtml(scratch.path().string()));
  EXPECT_EQ(first, second);
  EXPECT_EQ(first, ReportHtml(Summary(kServoStop), FindReportFiles(scratch.path().string())));
}

TEST(ReportHtmlTest, TablesAreSortable) {
  const std::string page = ReportHtml(Summary(kServoStop), AllFiles());
  EXPECT_THAT(page, HasSubstr("<table class=\"sortable\" id=\"limits-table\">\n<thead><tr><th>joint</th>"
                              "<th data-sort=\"num\">angle</th><th data-sort=\"num\">velocity</th>"));
  EXPECT_THAT(page, HasSubstr("<table class=\"sortable\" id=\"collision-table\">"));
  EXPECT_THAT(page, HasSubstr(std::string(html::kSortScript)));
  EXPECT_THAT(std::string(html::kSortScript), HasSubstr("addEventListener(\"click\""));
  // self-contained: no external script, style or font
  EXPECT_THAT(page, Not(HasSubstr("http")));
  EXPECT_THAT(page, Not(HasSubstr("<script src")));
}

TEST(ReportHtmlTest, SparseSummaryFallsBackToLimitRatios) {
  const std::string page =
      ReportHtml(R"({"verdict": "pass", "limits": {"J0": {"angle": 0.25, "velocity": null}}})", {});
  EXPECT_THAT(
      page,
      HasSubstr("<tr><td>J0</td><td class=\"n ok\" data-v=\"0.25\"><span class=\"bar\"><span "
                "style=\"width:25.0%\"></span></span>0.250</td><td class=\"n off\" data-v=\"\">—</td>"));
  EXPECT_THAT(page, HasSubstr("No collision pairs in this summary."));
  EXPECT_THAT(page, HasSubstr("No timings in this summary."));
  EXPECT_THAT(page, HasSubstr("<tr><th>stop</th><td>—</td></tr>"));
}

TEST(ReportHtmlTest, BadSummaryIsAnErrorNamingTheFile) {
  EXPECT_THAT([] { ReportHtml("{\"verdict\": ", {}); },
              ThrowsMessage<std::runtime_error>(HasSubstr("not valid JSON")));
  EXPECT_THAT([] { ReportHtml("[1, 2]", {}); },
              ThrowsMessage<std::runtime_error>(HasSubstr("not a JSON object")));
  ScratchDir scratch("bad");
  const std::string dir = scratch.path().string();
  EXPECT_THAT([&] { WriteReportHtml(dir); },
              ThrowsMessage<std::runtime_error>(HasSubstr(dir + "/summary.json: cannot read")));
  std::ofstream(scratch.path() / "summary.json") << "not json";
  EXPECT_THAT([&] { WriteReportHtml(dir); },
              ThrowsMessage<std::runtime_error>(HasSubstr(dir + "/summary.json: not valid JSON")));
  EXPECT_FALSE(fs::exists(scratch.path() / "report.html"));
}

}  // namespace
}  // namespace odori
