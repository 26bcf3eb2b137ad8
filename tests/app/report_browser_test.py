#!/usr/bin/env python3
"""The run reports (ringtwist areas / cycle / map --report) in a real browser.

Headless Chromium loads each report.html from its file with the network cut off, takes a
screenshot, and this test checks that the screenshot is not blank, that the page logged no
console error, that every <img> decoded (naturalWidth > 0) and that the page references
nothing outside itself. A page with a broken picture and a console error must fail the same
checks (the checks can fail). Exit 77 (skipped) only when no chromium is installed;
scripts/setup.sh installs it, so CI runs this.

usage: report_browser_test.py RINGTWIST_EXE CASES_DIR WORK_DIR
"""
import os
import re
import shutil
import struct
import subprocess
import sys
import zlib

SKIP = 77


def png_pixels(path):
    """(width, height, rows of RGB bytes) of an 8-bit RGB/RGBA PNG, with the standard library."""
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(path + " is not a PNG")
    pos, idat, width, height, colour_type = 8, b"", 0, 0, 2
    while pos < len(data):
        n = struct.unpack(">I", data[pos:pos + 4])[0]
        kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            width, height, depth, colour_type = struct.unpack(">IIBB", body[:10])
            if depth != 8 or colour_type not in (2, 6):
                raise ValueError("%s: expected 8-bit RGB(A), got depth %d type %d" % (path, depth, colour_type))
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    bpp = 3 if colour_type == 2 else 4
    raw, stride, rows, prev, p = zlib.decompress(idat), width * bpp, [], bytearray(width * bpp), 0
    for _ in range(height):
        f, line = raw[p], bytearray(raw[p + 1:p + 1 + stride])
        p += 1 + stride
        for x in range(stride):
            a = line[x - bpp] if x >= bpp else 0
            b = prev[x]
            c = prev[x - bpp] if x >= bpp else 0
            if f == 1:
                line[x] = (line[x] + a) & 255
            elif f == 2:
                line[x] = (line[x] + b) & 255
            elif f == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                pp = a + b - c
                pa, pb, pc = abs(pp - a), abs(pp - b), abs(pp - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return width, height, rows, bpp


def distinct_colours(path, step=3):
    w, h, rows, bpp = png_pixels(path)
    seen = set()
    for y in range(0, h, step):
        row = rows[y]
        for x in range(0, w, step):
            seen.add(row[bpp * x:bpp * x + 3])
    return len(seen)


CHECK_SCRIPT = """<script>
window.addEventListener('load', function () {
  var imgs = document.images, broken = 0;
  for (var i = 0; i < imgs.length; ++i) if (!(imgs[i].complete && imgs[i].naturalWidth > 0)) ++broken;
  var p = document.createElement('p');
  p.id = 'ringtwist-check';
  p.textContent = 'images=' + imgs.length + ' broken=' + broken;
  document.body.appendChild(p);
});
</script>
"""


def chromium_args(profile):
    return ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
            "--no-default-browser-check", "--user-data-dir=" + profile,
            # no network: every host unresolvable, every connection to a dead proxy
            "--host-resolver-rules=MAP * ~NOTFOUND", "--proxy-server=127.0.0.1:9",
            "--enable-logging=stderr", "--v=0"]


def console_errors(stderr):
    """The page's console messages. Chromium logs each as "INFO:CONSOLE:<line>] ..." whatever
    its level, and a report has no script: any message (a refused load, a CSP violation, an
    error) is a fault."""
    return [line for line in stderr.splitlines()
            if ":CONSOLE" in line or "Refused to load" in line or "net::ERR_" in line]


def check_page(browser, html, work, name):
    """Problems with one page (empty: none)."""
    problems = []
    profile = os.path.join(work, "profile_" + name)
    shot = os.path.join(work, name + ".png")
    if os.path.exists(shot):
        os.remove(shot)
    text = open(html, encoding="utf-8").read()
    for ref in re.findall(r'(?:src|href)\s*=\s*"([^"]*)"', text):
        if not ref.startswith("data:") and not ref.startswith("#"):
            problems.append("%s references %s outside the page" % (name, ref))
    run = subprocess.run([browser] + chromium_args(profile) +
                         ["--window-size=1280,2400", "--screenshot=" + shot, "file://" + os.path.abspath(html)],
                         capture_output=True, text=True, timeout=180)
    if not os.path.exists(shot):
        return problems + ["%s: no screenshot (exit %d): %s" % (name, run.returncode, run.stderr[-2000:])]
    colours = distinct_colours(shot)
    if colours < 50:
        problems.append("%s: the screenshot is blank or nearly (%d colours)" % (name, colours))
    problems += ["%s: console: %s" % (name, e) for e in console_errors(run.stderr)]
    # The images: the same page with a checking script (the report itself carries none, and
    # its Content-Security-Policy would refuse one).
    checked = os.path.join(work, name + "_checked.html")
    body = re.sub(r'<meta http-equiv="Content-Security-Policy"[^>]*>', "", text)
    open(checked, "w", encoding="utf-8").write(body.replace("</body>", CHECK_SCRIPT + "</body>"))
    dom = subprocess.run([browser] + chromium_args(profile + "_dom") +
                         ["--dump-dom", "file://" + os.path.abspath(checked)],
                         capture_output=True, text=True, timeout=180)
    m = re.search(r'id="ringtwist-check">images=(\d+) broken=(\d+)<', dom.stdout)
    if m is None:
        problems.append("%s: the image check did not run (exit %d): %s" % (name, dom.returncode, dom.stderr[-2000:]))
    else:
        images, broken = int(m.group(1)), int(m.group(2))
        expected = len(re.findall(r"<img ", text))
        if images != expected or images == 0:
            problems.append("%s: %d images in the browser, %d in the file" % (name, images, expected))
        if broken:
            problems.append("%s: %d of %d images did not decode" % (name, broken, images))
    problems += ["%s (image check): console: %s" % (name, e) for e in console_errors(dom.stderr)]
    return problems


def main():
    exe, cases, work = sys.argv[1], sys.argv[2], sys.argv[3]
    browser = shutil.which("chromium") or shutil.which("chromium-browser") or shutil.which("google-chrome")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    runs = {
        "areas": [exe, "areas", os.path.join(cases, "top_ring_barrel.toml"), "--report", "--size", "900x650"],
        "cycle": [exe, "cycle", os.path.join(cases, "engine_5p4_v8_2000rpm.toml"), "--positions", "346",
                  "--report", "--size", "900x650"],
        "map": [exe, "map", os.path.join(cases, "engine_5p4_v8_2000rpm.toml"), "--speeds", "2000,3000",
                "--vacuum", "0,10", "--report", "--size", "900x650"],
    }
    pictures = {"areas": 2, "cycle": 6, "map": 5}  # cycle: 5 charts and the groove at 346 deg
    problems = []
    for name, cmd in runs.items():
        out = os.path.join(work, name)
        r = subprocess.run(cmd + ["--out", out], capture_output=True, text=True, timeout=600)
        if r.returncode != 0:
            problems.append("%s: exit %d: %s" % (" ".join(cmd), r.returncode, r.stderr))
            continue
        html = os.path.join(out, "report.html")
        text = open(html, encoding="utf-8").read()
        n = len(re.findall(r'<img [^>]*src="data:image/png;base64,', text))
        if n != pictures[name]:
            problems.append("%s: %d embedded pictures, expected %d" % (name, n, pictures[name]))
        for needed in ("<h2>Key numbers</h2>", "<h2>Warnings</h2>", "<h2>Versions</h2>", "<h2>Inputs: "):
            if needed not in text:
                problems.append("%s: the report has no %s" % (name, needed))
        if browser is not None:
            problems += check_page(browser, html, work, name)
    if browser is None:
        for p in problems:
            print("FAIL:", p)
        if problems:
            return 1
        print("SKIPPED (the reports were written and checked as files): no chromium on PATH "
              "(Debian package 'chromium'; scripts/setup.sh installs it)")
        return SKIP
    # The checks can fail: a page with a missing picture and a console error.
    bad = os.path.join(work, "bad.html")
    open(bad, "w").write('<!DOCTYPE html><html><body><h1>bad</h1><img src="data:image/png;base64,AAAA">'
                         '<img src="missing.png"><script>console.error("boom")</script></body></html>')
    caught = check_page(browser, bad, work, "bad")
    for what in ("outside the page", "did not decode", "console"):
        if not any(what in c for c in caught):
            problems.append("the checks missed a broken page's '%s' (found: %s)" % (what, caught))
    for p in problems:
        print("FAIL:", p)
    if not problems:
        print("ok: areas, cycle and map reports load without network, render, have no console "
              "errors and no missing images")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
