#!/usr/bin/env python3
"""End-to-end check of report.html in headless Chromium, offline.

usage: check_report_browser.py CHROMIUM REPORT.html [--screenshot OUT.png]

1. Opens the page from file:// (no network: any request would be refused and logged), lets
   it play for a few seconds of virtual time and reads the page's own markers from the DOM:
   the script ran (data-ready), logged no error (data-errors, #errors), played frames
   (data-frames-played) and moved the arm in time (the clock). The page's keyboard self-test
   (#selftest) drives Space, the arrows, Home and End and must report "pass".
2. Takes a screenshot and requires it not to be blank: most of it drawn, the arm's colour on it.
Console messages are read too: an uncaught exception or a refused request fails the check.
Exit 0 when all holds, 1 otherwise.
"""
import re
import struct
import subprocess
import sys
import tempfile
import zlib
from pathlib import Path

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--disable-extensions", "--mute-audio", "--hide-scrollbars",
         # offline: nothing resolves and every connection goes to a closed port
         "--host-resolver-rules=MAP * ~NOTFOUND", "--proxy-server=127.0.0.1:9",
         "--enable-logging=stderr", "--v=0"]


def chromium(binary, args, timeout=60):
    with tempfile.TemporaryDirectory(prefix="heptaplan-chromium-") as profile:
        run = subprocess.run([binary, *FLAGS, f"--user-data-dir={profile}", *args],
                             capture_output=True, text=True, timeout=timeout)
    return run.stdout, run.stderr


def console_problems(log):
    bad = []
    for line in log.splitlines():
        if "CONSOLE" in line and re.search(r"Uncaught|Refused|net::ERR|Error|Content Security Policy|blocked", line):
            bad.append(line.strip())
    return bad


def decode_png(data):
    """(width, height, channels, bytes) of an 8-bit RGB or RGBA PNG."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, width = 8, b"", None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and colour in (2, 6), f"unexpected PNG format {depth}/{colour}"
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw, stride = zlib.decompress(idat), width * channels
    out, prev = bytearray(), bytearray(stride)
    for y in range(height):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b, c = prev[i], prev[i - channels] if i >= channels else 0
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        out += line
        prev = line
    return width, height, channels, bytes(out)


def main():
    if len(sys.argv) < 3:
        print(__doc__)
        return 2
    binary, page = sys.argv[1], Path(sys.argv[2]).resolve()
    shot = Path(sys.argv[sys.argv.index("--screenshot") + 1]) if "--screenshot" in sys.argv else None
    failures = []
    url = page.as_uri()

    # A loaded machine (CI runs the sanitizer suite beside it) can starve headless Chromium's
    # animation frames within the virtual-time budget: a page that does not play is loaded up to
    # three times before that counts; a page that never plays fails all three.
    for attempt in range(3):
        dom, log = chromium(binary, ["--virtual-time-budget=4000", "--dump-dom", url])
        body = re.search(r"<body([^>]*)>", dom)
        attrs = dict(re.findall(r'([\w-]+)="([^"]*)"', body.group(1))) if body else {}
        if attrs.get("data-status") != "success" or int(attrs.get("data-frames-played", "0")) >= 2:
            break
    if attrs.get("data-ready") != "true":
        failures.append(f"the page's script did not finish starting: {attrs or dom[:300]}")
    if attrs.get("data-errors") != "0":
        errors = re.search(r'<pre id="errors"[^>]*>(.*?)</pre>', dom, re.S)
        failures.append(f"script errors: {attrs.get('data-errors')}: {errors.group(1) if errors else ''}")
    played = int(attrs.get("data-frames-played", "0"))
    clock = re.search(r'<output id="clock"[^>]*>t = ([0-9.]+) s', dom)
    if attrs.get("data-status") == "success":
        if played < 2 or attrs.get("data-playing") != "true":
            failures.append(f"the animation did not play: {played} frames, playing={attrs.get('data-playing')}")
        if not clock or float(clock.group(1)) <= 0:
            failures.append("the clock did not move")
    failures += [f"console: {line}" for line in console_problems(log)]

    dom, log = chromium(binary, ["--virtual-time-budget=2000", "--dump-dom", url + "#selftest"])
    selftest = re.search(r'data-selftest="([^"]*)"', dom)
    if not selftest or selftest.group(1) != "pass":
        failures.append(f"keyboard self-test: {selftest.group(1) if selftest else 'did not run'}")
    failures += [f"console (self-test): {line}" for line in console_problems(log)]

    with tempfile.TemporaryDirectory(prefix="heptaplan-shot-") as tmp:
        png = Path(tmp) / "report.png"
        chromium(binary, ["--virtual-time-budget=1500", "--window-size=1280,900", f"--screenshot={png}", url])
        if not png.exists():
            failures.append("no screenshot")
        else:
            width, height, channels, pixels = decode_png(png.read_bytes())
            if (width, height) != (1280, 900):
                failures.append(f"screenshot is {width}x{height}")
            n = width * height
            background = {(246, 247, 249), (255, 255, 255)}
            drawn = sum(1 for i in range(0, len(pixels), channels) if tuple(pixels[i:i + 3]) not in background)
            arm = sum(1 for i in range(0, len(pixels), channels)
                      if abs(pixels[i] - 11) < 24 and abs(pixels[i + 1] - 48) < 24 and abs(pixels[i + 2] - 80) < 24)
            if drawn < 0.05 * n:
                failures.append(f"the screenshot is blank ({drawn} of {n} pixels drawn)")
            if attrs.get("data-status") == "success" and arm < 200:
                failures.append(f"no arm on the screenshot ({arm} pixels of its colour)")
            if shot:
                shot.write_bytes(png.read_bytes())

    for f in failures:
        print("FAIL", f)
    print(f"{page}: {'plays in the browser' if not failures else str(len(failures)) + ' problems'}"
          f" ({played} frames played)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
