#!/usr/bin/env python3
"""Every kind of `leosim report` page, loaded offline in headless Chromium.

Makes a small folder of each kind leosim writes (a run, a lighting study, a detection benchmark, a
convergence study, a dataset), writes its report, loads the page from disk in Chromium with the
network off, and fails on any console message or script error, a chart with no points, or a chart
whose point count differs from the rows of the CSV it plots. A screenshot of each page is kept in
WORKDIR/screenshots as the test's artefact.

    report_in_chromium.py LEOSIM SOURCE_DIR WORKDIR
"""
import csv
import html
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

LEOSIM, SOURCE, WORK = sys.argv[1], os.path.abspath(sys.argv[2]), os.path.abspath(sys.argv[3])
DEFAULT = os.path.join(SOURCE, "configs/scenarios/default.yaml")
V2E_SENSOR = os.path.join(SOURCE, "configs", "sensors", "davis346_v2e_defaults.yaml")
MODEL = os.path.join(SOURCE, "assets/models/ring_filter.pt")
failures = []


def leosim(*args):
    r = subprocess.run([LEOSIM, "-q", *args], capture_output=True, text=True, timeout=900)
    if r.returncode != 0:
        sys.exit(f"leosim {' '.join(args)} failed ({r.returncode}):\n{r.stdout}{r.stderr}")
    return r.stdout


def write(name, text):
    path = os.path.join(WORK, name)
    with open(path, "w") as f:
        f.write(text)
    return path


def chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        if shutil.which(name):
            return shutil.which(name)
    sys.exit("report_in_chromium.py: no chromium on PATH (tools/install-deps.sh installs it)")


def load(page, screenshot):
    """The page's DOM after its scripts ran, and the console lines Chromium logged."""
    profile = tempfile.mkdtemp(prefix="leosim-chromium-")
    common = [chromium(), "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--user-data-dir=" + profile,
              # Offline: every request but the file itself goes nowhere.
              "--proxy-server=127.0.0.1:9", "--proxy-bypass-list=<-loopback>", "--host-resolver-rules=MAP * ~NOTFOUND",
              "--virtual-time-budget=10000", "--enable-logging=stderr", "--v=0"]
    url = "file://" + page
    try:
        dom = subprocess.run(common + ["--dump-dom", url], capture_output=True, text=True, timeout=180)
        subprocess.run(common + ["--window-size=1200,2400", "--screenshot=" + screenshot, url], capture_output=True, text=True, timeout=180)
    finally:
        shutil.rmtree(profile, ignore_errors=True)
    console = [line for line in dom.stderr.splitlines() if ":CONSOLE" in line]
    return dom.stdout, console


def csv_rows(path, skip):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))[1:]
    return sum(1 for r in rows if r and not (skip and r[0] == skip))


def check(kind, folder, page, expected_charts):
    shot = os.path.join(WORK, "screenshots", kind + ".png")
    dom, console = load(page, shot)
    m = re.search(r'<pre id="leosim-status">(.*?)</pre>', dom, re.S)
    if not m:
        failures.append(f"{kind}: the page has no status element (did it load?)")
        return
    status = json.loads(html.unescape(m.group(1)))
    problems = []
    if not status.get("done"):
        problems.append("the page script did not finish")
    problems += [f"script error: {e}" for e in status.get("errors", [])]
    problems += [f"console: {line}" for line in console]
    drawn = [c["id"] for c in status.get("charts", [])]
    problems += [f"no chart {c} (charts: {drawn})" for c in expected_charts if c not in drawn]
    for c in status.get("charts", []):
        if not c["drawn"]:
            problems.append(f"chart {c['id']} was not drawn")
        if not c["points"] or min(c["points"]) == 0 or min(c["values"]) == 0:
            problems.append(f"chart {c['id']} is empty: points {c['points']}, values {c['values']}")
        if c["csv"]:
            rows = csv_rows(os.path.join(folder, c["csv"]), c["skip"])
            if any(p != rows for p in c["points"]):
                problems.append(f"chart {c['id']}: points per series {c['points']}, but {c['csv']} has {rows} rows")
    if kind == "run" and not (status.get("viewer") and status["viewer"]["frames"] > 0 and status["viewer"]["aps_frames"] > 0):
        problems.append(f"the event-frame viewer has no frames or no APS frames: {status.get('viewer')}")
    if not os.path.exists(shot) or os.path.getsize(shot) < 10000:
        problems.append("no screenshot")
    failures.extend(f"{kind}: {p}" for p in problems)
    print(f"{kind}: {len(status.get('charts', []))} charts, viewer {status.get('viewer')}, "
          f"{'ok' if not problems else str(len(problems)) + ' problems'} ({shot})")


def main():
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(os.path.join(WORK, "screenshots"))
    # 0.3 s of the default scenario where the ring is near enough to be found in windows of 8000 events,
    # at the near-noiseless sensor the committed model was trained for (at the measured one it finds
    # no ring, and a page of error charts without errors is not what this test is after).
    near = write("near.yaml", f"extends: [{DEFAULT}, {V2E_SENSOR}]\ndetect: {{events_per_window: 8000}}\n")
    cut = write("cut.yaml", f"extends: {near}\nrun: {{start_s: 0.8, end_s: 1.1}}\n")
    run = os.path.join(WORK, "run")
    leosim("run", cut, "--out", run)  # a run writes its own report.html
    check("run", run, os.path.join(run, "report.html"), ["saturation", "centre-error", "pose-error"])

    study_cfg = write("study.yaml", f"study:\n  scenario: {DEFAULT}\n  run: {{start_s: 0.0, end_s: 0.1}}\n"
                                    "  sun_azimuth_deg: [90, 180]\n  sun_elevation_deg: [30]\n")
    study = os.path.join(WORK, "study")
    leosim("study", "lighting", study_cfg, "--out", study)
    leosim("report", study)
    check("lighting", study, os.path.join(study, "report.html"), ["lighting-0", "lighting-1"])

    portless = write("portless.yaml", f"extends: {DEFAULT}\nmockup: {{port: {{present: false}}}}\n")
    suite = write("suite.yaml", f"benchmark:\n  name: short\n  model: {MODEL}\n  scenarios:\n"
                                f"    - {{name: with_port, scenario: {near}, start_s: 0.8, end_s: 1.1}}\n"
                                f"    - {{name: without_port, scenario: {portless}, start_s: 0.2, end_s: 0.3}}\n")
    bench = os.path.join(WORK, "benchmark")
    leosim("benchmark", "detection", suite, "--out", bench)
    page = os.path.join(WORK, "benchmark.html")
    leosim("report", bench, "--out", page)  # --out puts the page elsewhere
    check("benchmark", bench, page, ["benchmark-rate", "benchmark-error", "benchmark-centre", "benchmark-pose"])

    conv = os.path.join(WORK, "convergence")
    leosim("study", "convergence", DEFAULT, "--out", conv, "--start-s", "0.3", "--end-s", "0.33", "--rate-hz", "200", "--spp", "1,2",
           "--reference-spp", "4")
    leosim("report", conv)
    check("convergence", conv, os.path.join(conv, "report.html"), ["convergence"])

    ds_cfg = write("dataset.yaml", "dataset:\n  events_per_window: 2000\n  held_out: none\n  sequences:\n"
                                   f"    - {{name: early, scenario: {DEFAULT}, start_s: 0.0, end_s: 0.15}}\n")
    ds = os.path.join(WORK, "dataset")
    leosim("dataset", ds_cfg, "--out", ds)
    leosim("report", ds)
    check("dataset", ds, os.path.join(ds, "report.html"), ["dataset-sequences"])

    if failures:
        print("\n".join(failures), file=sys.stderr)
        sys.exit(1)


main()
