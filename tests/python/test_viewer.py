"""The gait viewer's pages in a headless browser (Chromium, installed by `cargo xtask deps
--tests`): the pages that `scenario walk`, `simulate --html`, `orchestrator view` (two runs) and
`robustness --plot-case` (a push) write open from a file, draw the figure, the plots and the
summary, move with the time (`#t=...` in the address opens a page paused there), and log no
JavaScript error: errors.js records window errors and console.error into the <html> element's
data-js-errors, read from --dump-dom, and Chromium's own log (--enable-logging=stderr) must hold
no "Uncaught". Without Chromium the tests skip, except under CI=true, where they fail.
"""
import json
import os
import re
import shutil
import signal
import subprocess
import tempfile

import pytest

from conftest import FMU_DIR, ROOT, release_binary, run_checked

GAITS = ROOT / "orchestrator" / "gaits"
# Every plot of the page: hip, knee, ankle × angle, θref, k, b, and the vertical force.
PANELS = [f"{j}-{q}" for q in ("angle", "theta_ref", "stiffness", "damping") for j in ("hip", "knee", "ankle")] + ["grf"]
# A browser run that takes longer than this has hung: it is killed and the test fails.
BROWSER_TIMEOUT_S = 60


def chromium():
    path = shutil.which("chromium")
    if path is None:
        message = "chromium is not installed: `cargo xtask deps --tests` installs it (Debian package chromium)"
        if os.environ.get("CI", "").lower() in ("1", "true", "yes"):
            pytest.fail(message)
        pytest.skip(message)
    return path


def browse(page, workdir, *args, at=None):
    """Runs headless Chromium on `page` (opened at time `at` when given) with `args`; returns its
    stdout after checking that its log holds no uncaught JavaScript error."""
    profile = tempfile.mkdtemp(prefix="chromium-", dir=workdir)
    command = [
        chromium(), "--headless", "--disable-gpu", "--no-first-run", "--no-default-browser-check",
        f"--user-data-dir={profile}", "--hide-scrollbars", "--enable-logging=stderr", "--v=0",
        "--virtual-time-budget=3000", *args, page.as_uri() + (f"#t={at}" if at is not None else ""),
    ]
    if os.geteuid() == 0:
        # Chromium's sandbox refuses to run as root (CI containers).
        command.insert(1, "--no-sandbox")
    # Its own process group, so that a hung browser and its renderers are all killed.
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)
    try:
        stdout, stderr = process.communicate(timeout=BROWSER_TIMEOUT_S)
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGKILL)
        process.communicate()
        pytest.fail(f"chromium did not finish within {BROWSER_TIMEOUT_S} s on {page}")
    finally:
        shutil.rmtree(profile, ignore_errors=True)
    assert process.returncode == 0, f"chromium exited {process.returncode}:\n{stderr[-3000:]}"
    uncaught = [line for line in stderr.splitlines() if "Uncaught" in line]
    assert not uncaught, "JavaScript errors in chromium's log:\n" + "\n".join(uncaught)
    return stdout


def dom(page, workdir, at=None):
    """The page's DOM after its scripts ran, and the <html> element's attributes."""
    text = browse(page, workdir, "--dump-dom", at=at)
    root = re.search(r"<html([^>]*)>", text)
    assert root, text[:2000]
    attributes = dict(re.findall(r'([\w-]+)="([^"]*)"', root.group(1)))
    errors = json.loads(attributes.get("data-js-errors", "null").replace("&quot;", '"'))
    assert errors == [], f"JavaScript errors on {page}: {errors}"
    assert attributes.get("data-ready") == "1", f"{page} did not finish drawing: {attributes}"
    return text, attributes


def screenshot(page, workdir, at, name):
    path = workdir / name
    browse(page, workdir, f"--screenshot={path}", "--window-size=1280,1600", at=at)
    assert path.is_file() and path.stat().st_size > 10_000, f"no screenshot of {page}"
    return path.read_bytes()


def canvases(text):
    """Each <canvas> element's attributes."""
    return [dict(re.findall(r'([\w-]+)="([^"]*)"', c)) for c in re.findall(r"<canvas([^>]*)>", text)]


@pytest.fixture(scope="module")
def pages(tmp_path_factory):
    """A 10 s open-loop walk (`scenario walk`), a closed-loop one (`simulate --html`), both in
    one page (`view`), and a pushed walk (`robustness --plot-case`)."""
    chromium()
    out = tmp_path_factory.mktemp("viewer")
    orchestrator = release_binary("orchestrator")
    run_checked([orchestrator, "scenario", "walk", "--params", GAITS / "robust-open-loop-1.33.json", "--out-dir", out / "open", "--fmu-dir", FMU_DIR])
    run_checked([orchestrator, "simulate", "--params", GAITS / "robust-closed-loop-1.33.json", "-o", out / "closed.csv", "--html", "--fmu-dir", FMU_DIR])
    run_checked([orchestrator, "view", out / "open", out / "closed.csv", "--label", "open loop", "--label", "closed loop", "-o", out / "compare.html"])
    battery = out / "battery.toml"
    battery.write_text("[scan.payload]\ngrid = [5]\n")
    run_checked([orchestrator, "robustness", "--in-process", "--params", GAITS / "robust-closed-loop-1.33.json", "--battery", battery,
                 "--out-dir", out / "pushed", "--threads", "2", "--plot-case", "push-forward:20:0.25"])
    return {
        "dir": out,
        "scenario": out / "open" / "walk_viewer.html",
        "simulate": out / "closed_viewer.html",
        "compare": out / "compare.html",
        "pushed": out / "pushed" / "case_push-forward_20_at_25_viewer.html",
    }


def test_a_10_s_page_is_well_under_2_mb(pages):
    for name in ("scenario", "simulate"):
        size = pages[name].stat().st_size
        assert 100_000 < size < 1_000_000, f"{name}: {size} bytes"
    assert pages["compare"].stat().st_size < 2_000_000


@pytest.mark.parametrize("name", ["scenario", "simulate"])
def test_the_page_shows_the_figure_plots_and_summary(pages, name):
    text, attributes = dom(pages[name], pages["dir"], at=2.5)
    assert attributes["data-t"] == "2.500", attributes
    drawn = canvases(text)
    figure = [c for c in drawn if c.get("id") == "figure-0"]
    assert len(figure) == 1 and float(figure[0]["data-hip-x"]) > 1.0, drawn
    plots = {c["data-panel"]: c for c in drawn if "data-panel" in c}
    assert sorted(plots) == sorted(PANELS), sorted(plots)
    assert all(c["data-lines"] == "2" for c in plots.values()), plots
    summary = re.search(r'<table id="summary">(.*?)</table>', text, re.S).group(1)
    for row in ("stop", "completed", "stride (steady cycle)", "Winter r hip / knee / ankle", "active torque", "cadence"):
        assert row in summary, f"{name}: no {row!r} in the summary:\n{summary}"


def test_the_figure_moves_with_the_time(pages):
    page, workdir = pages["scenario"], pages["dir"]
    early, late = screenshot(page, workdir, 2.0, "early.png"), screenshot(page, workdir, 6.0, "late.png")
    assert early != late, "the screenshots at t = 2 s and t = 6 s are the same"
    # The figure's own pixels differ (not only the clock and the cursors), and it walked on.
    figures = [next(c for c in canvases(dom(page, workdir, at=t)[0]) if c.get("id") == "figure-0") for t in (2.0, 6.0)]
    assert figures[0]["data-digest"] != figures[1]["data-digest"], figures
    assert float(figures[1]["data-hip-x"]) > float(figures[0]["data-hip-x"]) + 3.0, figures


def test_two_runs_side_by_side(pages):
    text, attributes = dom(pages["compare"], pages["dir"], at=4)
    drawn = canvases(text)
    assert [c["id"] for c in drawn if c.get("id", "").startswith("figure-")] == ["figure-0", "figure-1"], drawn
    assert all(c["data-lines"] == "4" for c in drawn if "data-panel" in c), drawn
    header = re.search(r'<table id="summary"><tr>(.*?)</tr>', text, re.S).group(1)
    assert "open loop" in header and "closed loop" in header, header
    assert "<title>open loop vs closed loop</title>" in text


def test_a_push_is_drawn_while_it_acts(pages):
    page = pages["pushed"]
    data = json.loads(re.search(r'<script type="application/json" id="data">(.*?)</script>', page.read_text(), re.S).group(1))
    push = data["runs"][0]["pushes"][0]
    assert push["force_n"] == [200.0, 0.0], push
    during = (push["from_s"] + push["to_s"]) / 2
    figure = lambda t: next(c for c in canvases(dom(page, pages["dir"], at=t)[0]) if c.get("id") == "figure-0")
    assert figure(during)["data-pushing"] == "true"
    assert figure(push["from_s"] - 1.0)["data-pushing"] == "false"


def test_the_page_plays_when_opened_without_a_time(pages):
    # Chromium's virtual time (a 3 s budget) runs some animation frames (how many varies, 0.3
    # to 4 s of play were seen): the time moved on from 0.
    _, attributes = dom(pages["simulate"], pages["dir"])
    assert 0.0 < float(attributes["data-t"]) < 10.0, attributes
