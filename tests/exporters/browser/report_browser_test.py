#!/usr/bin/python3
"""report.html in a real browser: headless Chromium (Debian's `chromium`) driven over the
DevTools protocol (python3-websocket).

Builds the sample with the program, opens OUT/report.html from file:// and checks that
  - the page logs no error and throws nothing (Runtime.exceptionThrown, console errors,
    Log.entryAdded errors) and makes no request but for the file itself and data: URIs;
  - every figure is there and not empty, with the counts the build's files give (90 faces in
    each low-mesh figure, 1540 in each high-mesh figure, one polyline per curve of curves.json);
  - the 3-D view draws: the canvas area of a screenshot holds many distinct colours.
Exits 77 (CTest: skipped) when chromium is not installed; any other failure exits 1.
Usage: report_browser_test.py --program BODYMODEL --recipe RECIPE.toml [--keep DIR]
"""
import argparse
import base64
import json
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import urllib.request
import zlib

SKIP = 77
TIMEOUT_S = 60  # for the whole browser part: the test can never hang CI


def chromium_path():
    for name in ("chromium", "chromium-browser"):
        path = shutil.which(name)
        if path:
            return path
    return None


def decode_png(data):
    """(width, height, rows of RGB tuples) of an 8-bit RGB or RGBA PNG."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "screenshot is not a PNG"
    pos, idat, width, height, channels = 8, b"", 0, 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and colour in (2, 6), f"PNG depth {depth} colour type {colour}"
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, previous, i = [], bytearray(stride), 0
    for _ in range(height):
        kind, line = raw[i], bytearray(raw[i + 1:i + 1 + stride])
        i += 1 + stride
        for x in range(stride):
            a = line[x - channels] if x >= channels else 0
            b = previous[x]
            c = previous[x - channels] if x >= channels else 0
            if kind == 1:
                line[x] = (line[x] + a) & 255
            elif kind == 2:
                line[x] = (line[x] + b) & 255
            elif kind == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append([tuple(line[x:x + 3]) for x in range(0, stride, channels)])
        previous = line
    return width, height, rows


class DevTools:
    """One page's DevTools connection: commands by id, every event kept."""

    def __init__(self, url):
        import websocket  # python3-websocket
        self.ws = websocket.create_connection(url, timeout=TIMEOUT_S, suppress_origin=True)
        self.next_id = 0
        self.events = []

    def call(self, method, **params):
        self.next_id += 1
        self.ws.send(json.dumps({"id": self.next_id, "method": method, "params": params}))
        while True:
            message = json.loads(self.ws.recv())
            if message.get("id") == self.next_id:
                if "error" in message:
                    raise AssertionError(f"{method}: {message['error']}")
                return message.get("result", {})
            if "method" in message:
                self.events.append(message)

    def wait_for(self, method, deadline):
        while time.monotonic() < deadline:
            for e in self.events:
                if e["method"] == method:
                    return e
            self.ws.settimeout(max(0.1, deadline - time.monotonic()))
            message = json.loads(self.ws.recv())
            if "method" in message:
                self.events.append(message)
        raise AssertionError(f"no {method} within {TIMEOUT_S} s")

    def evaluate(self, expression):
        result = self.call("Runtime.evaluate", expression=expression, returnByValue=True)
        if "exceptionDetails" in result:
            raise AssertionError(f"{expression}: {result['exceptionDetails']}")
        return result["result"].get("value")


def start_browser(chromium, profile):
    args = [chromium, "--headless=new", "--no-sandbox", f"--user-data-dir={profile}", "--remote-debugging-port=0",
            "--no-first-run", "--no-default-browser-check", "--disable-extensions", "--disable-background-networking",
            "--disable-component-update", "--disable-sync", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
            "--window-size=1100,900", "about:blank"]
    browser = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    port_file = os.path.join(profile, "DevToolsActivePort")
    deadline = time.monotonic() + TIMEOUT_S
    while time.monotonic() < deadline:
        if browser.poll() is not None:
            raise AssertionError(f"chromium exited with status {browser.returncode} before it listened")
        if os.path.exists(port_file):
            lines = open(port_file).read().split()
            if len(lines) >= 2:
                return browser, int(lines[0])
        time.sleep(0.1)
    raise AssertionError("chromium did not open its DevTools port")


def page_socket(port):
    deadline = time.monotonic() + TIMEOUT_S
    while time.monotonic() < deadline:
        with urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list", timeout=10) as r:
            pages = [t for t in json.load(r) if t.get("type") == "page"]
        if pages:
            return pages[0]["webSocketDebuggerUrl"]
        time.sleep(0.1)
    raise AssertionError("chromium shows no page")


COUNTS = """JSON.stringify((() => {
  const n = (s) => document.querySelectorAll(s).length;
  const ids = [...document.querySelectorAll('svg.figure')].map(s => s.id);
  const sizes = {};
  for (const id of ids) { const b = document.getElementById(id).getBoundingClientRect(); sizes[id] = [b.width, b.height]; }
  return {ids, sizes,
    curves: ['side', 'top', 'front'].map(v => n('#fig-curves-' + v + ' .curve')),
    curvesWithPoints: ['side', 'top', 'front'].map(v =>
      [...document.querySelectorAll('#fig-curves-' + v + ' .curve')].filter(e => e.getAttribute('points').trim().split(' ').length > 1).length),
    low: [n('#fig-low-side .face'), n('#fig-low-top .face')],
    high: [n('#fig-high-side .face'), n('#fig-high-top .face')],
    print: [n('#fig-print-side .shaded'), n('#fig-print-top .shaded')],
    fit: [n('#fig-fit-side .shaded'), n('#fig-fit-top .shaded')],
    bar: n('#fig-colour-bar rect'),
    worst: n('#worst-points tr') - 1,
    poses: [n('#fig-pose-top .pose-rest'), n('#fig-pose-top .pose-lateral'), n('#fig-pose-side .pose-rest'), n('#fig-pose-side .pose-dv')],
    correction: n('#fig-correction') + n('#corrections tr') + n('#no-correction'),
    correctionImage: document.getElementById('fig-correction')
        ? [document.getElementById('fig-correction').naturalWidth, document.getElementById('fig-correction').naturalHeight] : null,
    correctionRows: n('#corrections tr'),
    warnings: n('#warning-list li'),
    timings: n('#timing-table tr') - 1,
    inputs: n('#input-table tr') - 1,
    drawn: document.getElementById('viewer') ? document.getElementById('viewer').getAttribute('data-drawn') : null,
    note: document.getElementById('viewer-note') ? document.getElementById('viewer-note').textContent : null,
    canvas: (() => { const b = document.getElementById('viewer').getBoundingClientRect(); return [b.left + scrollX, b.top + scrollY, b.width, b.height]; })()
  };
})())"""


def check_page(devtools, report, manifest, curves):
    failures = []

    def expect(condition, what):
        if not condition:
            failures.append(what)

    url = "file://" + os.path.abspath(report)
    for domain in ("Page", "Runtime", "Log", "Network"):
        devtools.call(domain + ".enable")
    devtools.call("Page.navigate", url=url)
    deadline = time.monotonic() + TIMEOUT_S
    devtools.wait_for("Page.loadEventFired", deadline)
    while devtools.evaluate("document.getElementById('viewer') && document.getElementById('viewer').getAttribute('data-drawn')") != "yes":
        if time.monotonic() > deadline:
            failures.append("the 3-D view never finished drawing: " + str(devtools.evaluate("document.getElementById('viewer-note').textContent")))
            break
        time.sleep(0.1)
    counts = json.loads(devtools.evaluate(COUNTS))

    outputs = {o["path"]: o for o in manifest["outputs"]}
    low_faces = [o["faces"] for p, o in outputs.items() if p.startswith("low-") and o.get("format") in ("ply", "off", "obj")][0]
    high_faces = [o["faces"] for p, o in outputs.items() if p.startswith("high-") and o.get("format") in ("ply", "off", "obj")][0]
    expect(low_faces == 90 and high_faces == 1540, f"the sample's grids should have 90 and 1540 faces, manifest says {low_faces}, {high_faces}")
    expected_ids = ["fig-curves-side", "fig-curves-top", "fig-curves-front", "fig-low-side", "fig-low-top", "fig-high-side",
                    "fig-high-top", "fig-print-side", "fig-print-top", "fig-fit-side", "fig-fit-top", "fig-colour-bar",
                    "fig-pose-top", "fig-pose-side"]
    expect(counts["ids"] == expected_ids, f"figures {counts['ids']}, expected {expected_ids}")
    for figure, (w, h) in counts["sizes"].items():
        expect(w > 100 and h > 20, f"{figure} is drawn {w} x {h} px")
    n_curves = len(curves["curves"])
    expect(counts["curves"] == [n_curves] * 3, f"curve polylines {counts['curves']}, curves.json has {n_curves}")
    expect(counts["curvesWithPoints"] == [n_curves] * 3, f"curves with points {counts['curvesWithPoints']}")
    expect(counts["low"] == [low_faces] * 2, f"low-mesh faces drawn {counts['low']}, expected {low_faces}")
    expect(counts["high"] == [high_faces] * 2, f"high-mesh faces drawn {counts['high']}, expected {high_faces}")
    expect(min(counts["print"]) > 1000, f"print-mesh polygons {counts['print']}")
    # A closed surface seen from one side shows roughly half its faces.
    expect(all(high_faces // 4 < c < high_faces for c in counts["fit"]), f"fit-figure faces {counts['fit']} of {high_faces}")
    expect(counts["bar"] == 20, f"colour bar steps {counts['bar']}")
    expect(counts["worst"] == len(manifest["quality"]["worst_points"]), f"worst points listed {counts['worst']}")
    expect(counts["poses"] == [low_faces] * 4, f"posed faces {counts['poses']}")
    expect(counts["correction"] >= 1, "no correction section content")
    if "correction" in manifest:  # a photo was given: its figure decoded, and one table row per station
        expect(counts["correctionImage"] is not None and min(counts["correctionImage"]) > 100,
               f"the correction figure is {counts['correctionImage']}")
        expect(counts["correctionRows"] == 1 + len(manifest["correction"]["stations"]),
               f"correction table rows {counts['correctionRows']}, stations {len(manifest['correction']['stations'])}")
    expect(counts["warnings"] == len(manifest["warnings"]), f"warnings listed {counts['warnings']}")
    expect(counts["timings"] == len(manifest["timings_ms"]), f"timings listed {counts['timings']}")
    expect(counts["inputs"] == len(manifest["input_checksums"]), f"inputs listed {counts['inputs']}")

    # The 3-D view: the canvas area of a screenshot is not blank.
    x, y, w, h = counts["canvas"]
    shot = devtools.call("Page.captureScreenshot", format="png", captureBeyondViewport=True,
                         clip={"x": x, "y": y, "width": w, "height": h, "scale": 1})
    width, height, rows = decode_png(base64.b64decode(shot["data"]))
    pixels = [p for r in rows for p in r]
    distinct = len(set(pixels))
    background = sum(1 for p in pixels if p == (255, 255, 255))
    drawn = 1 - background / len(pixels)
    expect(distinct >= 64, f"the 3-D view shows {distinct} distinct colours in {width} x {height} px")
    expect(drawn > 0.05, f"the 3-D view covers {drawn:.1%} of its canvas")
    print(f"3-D view: {width} x {height} px, {distinct} distinct colours, {drawn:.1%} drawn")

    time.sleep(0.3)  # late console messages
    try:
        devtools.evaluate("1")
    except AssertionError:
        pass
    for e in devtools.events:
        m, p = e["method"], e["params"]
        if m == "Runtime.exceptionThrown":
            failures.append(f"exception: {p['exceptionDetails'].get('text')} {p['exceptionDetails'].get('exception', {}).get('description', '')}")
        elif m == "Runtime.consoleAPICalled" and p["type"] in ("error", "assert"):
            failures.append(f"console {p['type']}: {[a.get('value', a.get('description')) for a in p['args']]}")
        elif m == "Log.entryAdded" and p["entry"]["level"] == "error":
            failures.append(f"log error: {p['entry'].get('text')} {p['entry'].get('url', '')}")
        elif m == "Network.requestWillBeSent":
            u = p["request"]["url"]
            if u != url and not u.startswith("data:"):
                failures.append(f"network request: {u}")
    print(json.dumps({k: v for k, v in counts.items() if k not in ("sizes", "ids")}))
    return failures


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--program", required=True)
    parser.add_argument("--recipe", required=True)
    parser.add_argument("--keep", help="keep the output folder here")
    parser.add_argument("--screenshot", help="save a PNG of the whole page here")
    args = parser.parse_args()
    chromium = chromium_path()
    if not chromium:
        print("SKIP: chromium is not installed (scripts/install-deps installs it from scripts/debian-packages.txt)")
        return SKIP
    try:
        import websocket  # noqa: F401 (python3-websocket, used by DevTools)
    except ImportError:
        print("FAIL: python3-websocket is missing (scripts/install-deps installs it from scripts/debian-packages.txt)")
        return 1
    work = tempfile.mkdtemp(prefix="bodymodel-report-browser-")
    browser = None
    try:
        out = args.keep or os.path.join(work, "out")
        subprocess.run([args.program, "build", args.recipe, "-o", out, "--quiet"], check=True, timeout=600)
        report = os.path.join(out, "report.html")
        size = os.path.getsize(report)
        print(f"report.html: {size} bytes")
        manifest = json.load(open(os.path.join(out, "manifest.json")))
        curves = json.load(open(os.path.join(out, "curves.json")))
        browser, port = start_browser(chromium, os.path.join(work, "profile"))
        devtools = DevTools(page_socket(port))
        failures = check_page(devtools, report, manifest, curves)
        if args.screenshot:
            shot = devtools.call("Page.captureScreenshot", format="png", captureBeyondViewport=True)
            open(args.screenshot, "wb").write(base64.b64decode(shot["data"]))
        if size >= 5 * 1024 * 1024:
            failures.append(f"report.html is {size} bytes, over 5 MB")
        for f in failures:
            print("FAIL:", f)
        if not failures:
            print("report.html passes in", subprocess.run([chromium, "--version"], capture_output=True, text=True).stdout.strip())
        return 1 if failures else 0
    except Exception as e:  # a timeout of the DevTools connection, a browser that died: a failure, said once
        print(f"FAIL: {type(e).__name__}: {e}")
        return 1
    finally:
        if browser is not None:
            browser.kill()  # the browser this test started, by its handle
            browser.wait(timeout=30)
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
