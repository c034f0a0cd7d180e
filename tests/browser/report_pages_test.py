"""report.html and index.html in headless chromium (issue 16).

  report_pages_test.py ODORI_BINARY WORK_DIR

Runs the demo twice into WORK_DIR/results (--quick with the video, then
--quick --no-render), then checks in one chromium (browser_check.py):
  1. demo/report.html: no console error, no failed load, a screenshot that is
     not blank, a <video> that reaches readyState >= 2 and plays; its
     certificate table sorts on a header click;
  2. demo_no_render/report.html: the same without a video (no broken link);
  3. index.html: both rows, thumbnails loaded, sorting by experiment;
  4. the checker itself: copies of the real report with one fault each (a
     missing image, a missing video, a blank page, a console error, an
     exception, a video that never loads, one that does not advance) must
     each be reported.
Exit 0 when every check holds; 1 with the problems listed otherwise (also
when chromium is missing: scripts/setup.sh installs it, so that is a fault).
Run from the source root (ctest does): the demo config is experiments/demo.yaml.
"""

import os
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import browser_check  # noqa: E402

RUN_TIMEOUT_S = 120
FAULT_READY_TIMEOUT_S = 2.0  # a video fault needs no 10 s to show


def run_odori(odori, out_dir, *extra):
    cmd = [odori, "run", "experiments/demo.yaml", "--quick", "--out", out_dir] + list(extra)
    start = time.monotonic()
    done = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=RUN_TIMEOUT_S)
    if done.returncode != 0:
        sys.stdout.write(done.stdout.decode(errors="replace"))
        raise SystemExit("FAIL %s exited %d" % (" ".join(cmd), done.returncode))
    print("ran  %-60s %5.1f s" % (" ".join(cmd[1:]), time.monotonic() - start))


def url(path):
    return "file://" + os.path.abspath(path)


# After a click on header `column` of table `table`: the column's sort keys,
# in row order (numbers where they parse, missing = null).
SORT_JS = """(() => {
  const t = document.getElementById(%(table)r);
  t.tHead.rows[0].cells[%(column)d].click();
  return Array.from(t.tBodies[0].rows).map(r => {
    const c = r.cells[%(column)d], v = c.hasAttribute('data-v') ? c.getAttribute('data-v') : c.textContent;
    return %(numeric)s ? (v === '' ? null : parseFloat(v)) : v; });
})()"""


def check_sorting(browser, page_url, table, column, numeric):
    """Clicking a header sorts ascending, clicking again descending (missing last)."""
    page = browser_check.Page(browser)
    try:
        page.load(page_url)
        args = {"table": table, "column": column, "numeric": "true" if numeric else "false"}
        try:
            up = page.evaluate(SORT_JS % args)
            down = page.evaluate(SORT_JS % args)
        except browser_check.BrowserError as e:
            return ["%s: cannot sort: %s" % (table, e)] + page.errors()
        problems = page.errors()
    finally:
        page.close()
    present = lambda keys: [k for k in keys if k is not None]
    if len(up) < 2:
        problems.append("%s: fewer than 2 rows to sort" % table)
    if present(up) != sorted(present(up)) or present(down) != sorted(present(down), reverse=True):
        problems.append("%s column %d does not sort: %s then %s" % (table, column, up, down))
    if None in up and up.index(None) < len(present(up)):
        problems.append("%s column %d: a missing value sorts before a number" % (table, column))
    return problems


def write_fault(source, target, old, new):
    """A copy of `source` with `old` replaced by `new`; False when `old` is not there."""
    with open(source, encoding="utf-8") as f:
        text = f.read()
    if old not in text:
        return False
    with open(target, "w", encoding="utf-8") as f:
        f.write(text.replace(old, new, 1))
    return True


def main():
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    odori, work = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    try:
        print("chromium: " + browser_check.find_chromium())
    except browser_check.BrowserError as e:
        print("FAIL " + str(e) + " (scripts/setup.sh installs chromium)")
        return 1
    start = time.monotonic()
    shutil.rmtree(work, ignore_errors=True)
    results = os.path.join(work, "results")
    demo, no_render = os.path.join(results, "demo"), os.path.join(results, "demo_no_render")
    run_odori(odori, demo)
    run_odori(odori, no_render, "--no-render")
    for path in (os.path.join(demo, "report.html"), os.path.join(demo, "video.mp4"),
                 os.path.join(no_render, "report.html"), os.path.join(results, "index.html")):
        if not os.path.isfile(path):
            raise SystemExit("FAIL %s was not written" % path)

    # the faults the checker must catch, each in a copy of the real report
    # beside it (so that its relative media still resolve)
    report = os.path.join(demo, "report.html")
    problems = []
    def fault(name, old, new):
        target = os.path.join(demo, "fault_%s.html" % name)
        if not write_fault(report, target, old, new):
            problems.append("%s: %r not found to inject the fault %s" % (report, old, name))
            return None
        return target
    blank = os.path.join(work, "fault_blank.html")
    with open(blank, "w") as f:
        f.write("<!DOCTYPE html><html><head><title>blank</title></head><body></body></html>\n")
    cases = [  # (page, expect a video, problems that must all be reported)
        (fault("broken_image", 'src="contact_sheet.png"', 'src="contact_sheet_missing.png"'), False,
         ["image did not load: contact_sheet_missing.png", "failed to load: file://"]),
        (fault("missing_video", 'src="video.mp4"', 'src="missing.mp4"'), True,
         ["video: MediaError", "failed to load: file://"]),
        (fault("video_never_ready", 'preload="auto"', 'preload="none"'), True, ["video: readyState 0 < 2"]),
        (blank, False, ["blank screenshot"]),
        (fault("console_error", "<script>", '<script>console.error("injected fault");</script>\n<script>'), False,
         ["console.error: injected fault"]),
        (fault("exception", "<script>", "<script>null.injected;</script>\n<script>"), False,
         ["uncaught exception: TypeError"]),
        (fault("stalled_video", "</body>", '<script>document.getElementById("video").playbackRate = 0;</script>\n'
               "</body>"), True, ["video: currentTime advanced 0.000 s"]),
    ]

    log = os.path.join(work, "chromium.log")
    with browser_check.Browser(log_path=log, profile_parent=work) as browser:
        # the real pages
        for page, video in ((report, True), (os.path.join(no_render, "report.html"), False),
                            (os.path.join(results, "index.html"), False)):
            shot = os.path.join(work, os.path.relpath(page, results).replace("/", "_") + ".png")
            found = browser_check.check_page(browser, url(page), video, shot)
            v = browser_check.check_page.last_video if video else None
            if v and "advanced" in v:
                print("     video %dx%d, %.2f s long, readyState %d, +%.3f s in %.2f s, %s frames"
                      % (v["width"], v["height"], v["duration"], v["readyState"], v["advanced"], v["wall"],
                         v["frames"]))
            print(("FAIL " if found else "ok   ") + os.path.relpath(page, work))
            problems += ["%s: %s" % (os.path.relpath(page, work), p) for p in found]
        if 'id="video"' in open(os.path.join(no_render, "report.html")).read():
            problems.append("demo_no_render/report.html has a <video> without video.mp4")
        for page, table, column, numeric in ((report, "limits-table", 2, True), (report, "collision-table", 2, True),
                                             (os.path.join(results, "index.html"), "runs", 1, False)):
            found = check_sorting(browser, url(page), table, column, numeric)
            print(("FAIL " if found else "ok   ") + "sort %s column %d" % (table, column))
            problems += ["%s (sorting): %s" % (os.path.relpath(page, work), p) for p in found]

        # the checker catches each fault
        for page, video, expected in cases:
            if page is None:
                continue  # could not be injected: already a problem
            found = browser_check.check_page(browser, url(page), video, video_ready_timeout_s=FAULT_READY_TIMEOUT_S)
            missed = [e for e in expected if not any(e in p for p in found)]
            print(("FAIL " if missed else "ok   ") + "fault %-26s -> %s"
                  % (os.path.basename(page), " | ".join(found)[:160] or "nothing reported"))
            if missed:
                problems.append("the checker missed %s: expected %s, got %s" % (page, missed, found))

    print("%.1f s in all" % (time.monotonic() - start))
    for p in problems:
        print("FAIL " + p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
