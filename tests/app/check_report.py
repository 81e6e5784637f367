#!/usr/bin/env python3
"""Opens an HTML report in headless Chromium and checks the rendered page.

usage: check_report.py REPORT.html ROWS [PASS_ROWS FAIL_ROWS]
Runs `chromium --headless --dump-dom` (the DOM after the page's script ran), parses it with
html.parser and checks: the results table has ROWS rows (and PASS_ROWS / FAIL_ROWS with those
statuses, if given), there is at least one plot, and every plot was drawn by the script
(data-drawn="true", data-points > 0, a <polyline>), body data-plots-drawn == data-plots-total.
Chromium missing is a failure (scripts/install-deps.sh installs Debian's `chromium`).
"""
import html.parser
import os
import shutil
import subprocess
import sys
import tempfile


class Dom(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.rows = []       # data-status of each results row
        self.plots = []      # [attrs, polylines]
        self.body = {}
        self.in_plot = None
        self.in_results = False

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "body":
            self.body = a
        if tag == "table" and a.get("id") == "results":
            self.in_results = True
        if tag == "tr" and self.in_results and "result" in a.get("class", "").split():
            self.rows.append(a.get("data-status", ""))
        if tag == "svg" and "plot" in a.get("class", "").split():
            self.in_plot = [a, 0]
            self.plots.append(self.in_plot)
        if tag == "polyline" and self.in_plot is not None:
            self.in_plot[1] += 1

    def handle_endtag(self, tag):
        if tag == "table":
            self.in_results = False
        if tag == "svg":
            self.in_plot = None


def main():
    report, rows = sys.argv[1], int(sys.argv[2])
    want_pass = int(sys.argv[3]) if len(sys.argv) > 3 else None
    want_fail = int(sys.argv[4]) if len(sys.argv) > 4 else None
    browser = shutil.which("chromium") or shutil.which("chromium-browser")
    if browser is None:
        print("FAIL: chromium is not installed (scripts/install-deps.sh installs it)")
        return 1
    with tempfile.TemporaryDirectory() as profile:
        cmd = [browser, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
               "--no-first-run", "--disable-background-networking", "--disable-component-update",
               "--disable-sync", f"--user-data-dir={profile}", "--dump-dom",
               "file://" + os.path.abspath(report)]
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    if p.returncode != 0:
        print(f"FAIL: chromium exited {p.returncode}: {p.stderr[-2000:]}")
        return 1
    dom = Dom()
    dom.feed(p.stdout)
    ok = True
    print(f"rows {len(dom.rows)} ({dom.rows.count('pass')} pass, {dom.rows.count('fail')} fail), "
          f"plots {len(dom.plots)}, body drawn {dom.body.get('data-plots-drawn')} of "
          f"{dom.body.get('data-plots-total')}")
    if len(dom.rows) != rows:
        print(f"FAIL: expected {rows} table rows")
        ok = False
    if want_pass is not None and dom.rows.count("pass") != want_pass:
        print(f"FAIL: expected {want_pass} passing rows")
        ok = False
    if want_fail is not None and dom.rows.count("fail") != want_fail:
        print(f"FAIL: expected {want_fail} failing rows")
        ok = False
    if not dom.plots:
        print("FAIL: no plots")
        ok = False
    for attrs, lines in dom.plots:
        if attrs.get("data-drawn") != "true" or int(attrs.get("data-points", "0")) <= 0 or lines == 0:
            print(f"FAIL: plot {attrs.get('data-plot')} not drawn: {attrs}, {lines} polylines")
            ok = False
    if dom.body.get("data-plots-drawn") != str(len(dom.plots)) or \
            dom.body.get("data-plots-total") != str(len(dom.plots)):
        print("FAIL: the script did not finish drawing every plot")
        ok = False
    return 0 if ok else 1


sys.exit(main())
