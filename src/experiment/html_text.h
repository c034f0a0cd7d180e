// HTML building blocks of odori's static pages (report.html, index.html):
// escaping, URL paths, sortable tables with ratio bars, and the CSS and
// script both pages inline (no CDN: the pages open from disk).
#pragma once

#include <string>
#include <string_view>

namespace odori {
namespace html {

// `text` with &, <, >, " and ' replaced by entities: safe in element content

// and in quoted attribute values.
std::string Escape(std::string_view text);

// A relative path as a URL path: every byte but A-Z a-z 0-9 - . _ ~ and '/'

// percent-encoded (RFC 3986 §2.3), so a directory named "a b#1" still links.

// Escape() the result before putting it in an attribute.
std::string UrlPath(std::string_view path);

// A sort key for data-v: 9 significant digits; "Infinity" for +inf.
std::string SortKey(double value);

// A <td> for a peak/limit ratio (1.0 = at the limit): a bar full at 1.0, the

// ratio with 3 decimals and data-v for sorting. Class "over" (red) when

// `met` is false, "near" (amber) from 0.9, "ok" below. `title` (escaped

// here) is the tooltip, e.g. the peak, the limit and the time.
std::string RatioCell(double ratio, bool met, std::string_view title);

// A <td> for a limit that is off or a figure that is missing: "—", sorted last.
std::string OffCell(std::string_view text = "—");

// The CSS both pages use: tables, ratio bars (.bar > span, classes ok / near

// / over / off), the verdict badge (.pass / .fail) and sortable headers.
inline constexpr std::string_view kStyle = R"css(
body { font: 14px/1.4 system-ui, sans-serif; margin: 1.5em auto; max-width: 1180px; padding: 0 1em;
       color: #1b1f24; background: #fff; }
h1 { font-size: 1.6em; margin: .2em 0; }
h2 { font-size: 1.2em; margin: 1.4em 0 .4em; border-bottom: 1px solid #d0d7de; }
table { border-collapse: collapse; margin: .4em 0; }
th, td { border: 1px solid #d0d7de; padding: 3px 7px; text-align: left; vertical-align: middle; }
th { background: #f3f5f7; }
td.n { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
table.sortable th { cursor: pointer; user-select: none; }
table.sortable th[aria-sort=ascending]::after { content: " \25B2"; }
table.sortable th[aria-sort=descending]::after { content: " \25BC"; }
.badge { display: inline-block; padding: 2px 10px; border-radius: 4px; font-weight: bold; color: #fff; }
.badge.pass { background: #1a7f37; }
.badge.fail { background: #cf222e; }
.bar { display: inline-block; width: 70px; height: 9px; background: #eaeef2; margin-right: 6px;
       vertical-align: middle; }
.bar > span { display: block; height: 100%; background: #1a7f37; }
.near .bar > span { background: #bf8700; }
.over .bar > span { background: #cf222e; }
td.off { color: #8c959f; }
td.over { color: #cf222e; font-weight: bold; }
tr.stopped td { background: #ffebe9; }
img.thumb { width: 120px; max-height: 90px; object-fit: contain; display: block; }
#runs .bar { width: 36px; }
#runs td, #runs th { padding: 3px 5px; }
figure { display: inline-block; margin: .3em; }
figure img { max-width: 560px; width: 100%; }
video, img.sheet { max-width: 100%; }
.muted { color: #57606a; }
ul.reasons li { color: #cf222e; }
)css";

// Makes every <table class="sortable"> sortable by clicking a header: a <th

// data-sort="num"> compares the cells' data-v (a number; empty = missing,

// always last), any other header the cells' data-v or text. Clicking again

// reverses; the header gets aria-sort.
inline constexpr std::string_view kSortScript = R"js(
document.querySelectorAll("table.sortable").forEach(function (table) {
  var headers = table.tHead.rows[0].cells;
  Array.prototype.forEach.call(headers, function (th, column) {
    th.addEventListener("click", function () {
      var ascending = th.getAttribute("aria-sort") !== "ascending";
      var numeric = th.dataset.sort === "num";
      Array.prototype.forEach.call(headers, function (h) { h.removeAttribute("aria-sort"); });
      th.setAttribute("aria-sort", ascending ? "ascending" : "descending");
      function key(row) {
        var cell = row.cells[column];
        return cell.hasAttribute("data-v") ? cell.getAttribute("data-v") : cell.textContent;
      }
      var body = table.tBodies[0];
      Array.from(body.rows).sort(function (x, y) {
        var p = key(x), q = key(y);
        if (numeric) {
          if (p === "" || q === "") return (p === "") - (q === "");  // missing last
          p = parseFloat(p); q = parseFloat(q);
          return ascending ? p - q : q - p;
        }
        return ascending ? p.localeCompare(q) : q.localeCompare(p);
      }).forEach(function (row) { body.appendChild(row); });
    });
  });
});
)js";

}  // namespace html
}  // namespace odori
