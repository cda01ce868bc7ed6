#!/usr/bin/env python3
"""Structural checks of the figures and report a heptaplan run wrote, from the files alone.

usage: check_figures.py OUTDIR [--study]

Every SVG must be well-formed XML with finite coordinates and readable tick labels (1-2-5
steps, evenly spaced); joints.svg must have five panels, one curve per joint in each and two
dashed limit lines per joint; motion.svg and search.svg their parts; report.html must be
self-contained (nothing fetched: no src, no link, no URL but the SVG namespace), hold its
figures as well-formed SVG, and carry frame data that parses. Exit 0 when all hold, 1 with
a list of what failed.
"""
import html.parser
import json
import math
import re
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

SVG = "{http://www.w3.org/2000/svg}"
NUMBER = re.compile(r"-?\d+(?:\.\d+)?(?:e-?\d+)?|nan|inf", re.IGNORECASE)
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
    return ok


def numbers(text):
    return [float(x) for x in NUMBER.findall(text)]


def check_svg(name, text):
    try:
        root = ET.fromstring(text)
    except ET.ParseError as e:
        check(False, f"{name}: not well-formed XML ({e})")
        return None
    check(root.tag == SVG + "svg", f"{name}: root is not <svg>")
    width, height = float(root.get("width")), float(root.get("height"))
    for el in root.iter():
        for attr in ("d", "x", "y", "cx", "cy", "r", "width", "height", "transform", "stroke-width"):
            value = el.get(attr)
            if value is None or value.endswith("%"):
                continue
            for v in numbers(value):
                if not check(math.isfinite(v), f"{name}: non-finite {attr} on <{el.tag[len(SVG):]}>"):
                    return root
        if el.get("d"):
            xy = numbers(el.get("d"))
            check(all(-1 <= x <= width + 1 for x in xy[0::2]) and all(-1 <= y <= height + 1 for y in xy[1::2]),
                  f"{name}: a {el.get('class')} path leaves the figure")
    for group in root.iter(SVG + "g"):
        for axis in ("xtick", "ytick"):
            labels = [t for t in group.findall(SVG + "text") if t.get("class") == axis]
            if labels:
                check_ticks(f"{name} {group.get('id')} {axis}", labels, axis)
    return root


def check_ticks(where, labels, axis):
    values = []
    for t in labels:
        text = t.text.replace("\u2212", "-")
        if not check(re.fullmatch(r"-?\d+(\.\d+)?", text) is not None, f"{where}: tick label '{t.text}'"):
            return
        check(text not in ("-0", "-0.0", "-0.00"), f"{where}: negative zero '{t.text}'")
        values.append(float(text))
    if len(values) < 2:
        check(False, f"{where}: fewer than two ticks")
        return
    steps = [b - a for a, b in zip(values, values[1:])]
    step = abs(steps[0])
    check(step > 0 and all(abs(abs(s) - step) <= 1e-9 * max(1.0, step) for s in steps), f"{where}: uneven ticks {values}")
    mantissa = step / 10 ** math.floor(math.log10(step) + 1e-12)
    check(any(abs(mantissa - m) < 1e-6 for m in (1, 2, 5)), f"{where}: step {step} is not 1, 2 or 5 times a power of ten")
    # Labels ascend left to right (x) or bottom to top (y), evenly spaced in pixels.
    pos = [float(t.get("x" if axis == "xtick" else "y")) for t in labels]
    gaps = [b - a for a, b in zip(pos, pos[1:])]
    check(all(abs(g - gaps[0]) < 0.2 for g in gaps), f"{where}: tick labels unevenly placed")


def by_class(root, cls):
    return [el for el in root.iter() if el.get("class") == cls]


def check_joints(root, dof):
    panels = [g for g in root.iter(SVG + "g") if g.get("class") == "panel"]
    check([g.get("data-quantity") for g in panels] == ["angle", "velocity", "acceleration", "jerk", "torque"],
          "joints.svg: the five panels")
    for g in panels:
        q = g.get("data-quantity")
        curves = [p for p in g.iter(SVG + "path") if p.get("class") == "curve"]
        limits = [p for p in g.iter(SVG + "path") if p.get("class") == "limit"]
        check(sorted(int(c.get("data-joint")) for c in curves) == list(range(1, dof + 1)),
              f"joints.svg {q}: one curve per joint")
        for k in range(1, dof + 1):
            mine = [p for p in limits if p.get("data-joint") == str(k)]
            check(len(mine) == 2 and all(p.get("stroke-dasharray") for p in mine),
                  f"joints.svg {q}: two dashed limits of joint {k}")
        colours = {c.get("stroke") for c in curves}
        check(len(colours) == dof, f"joints.svg {q}: a colour per joint")
        check(len(by_class(g, "ylabel")) == 1 and "(" in by_class(g, "ylabel")[0].text, f"joints.svg {q}: a y label with units")
    check(any(t.text == "time (s)" for t in by_class(root, "xlabel")), "joints.svg: the time axis label")
    legend = [t.text for t in by_class(root, "legend") if t.tag == SVG + "text"]
    check([f"joint {k}" for k in range(1, dof + 1)] == legend[:dof], "joints.svg: a legend entry per joint")


def check_motion(root, success):
    check(len(by_class(root, "obstacle")) >= 0, "motion.svg: obstacles")
    check(len(by_class(root, "arm-end")) > 0, "motion.svg: the start and goal poses")
    check(len(by_class(root, "endpoint-label")) == 2, "motion.svg: A and B")
    check(len(by_class(root, "scale-label")) == 1 and by_class(root, "scale-label")[0].text.endswith(" m"),
          "motion.svg: a scale bar in metres")
    if success:
        check(len(by_class(root, "ee-trace")) == 1, "motion.svg: the end-effector trace")


class Page(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.external, self.ids, self.data = [], set(), None
        self._in_data = False

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if "id" in a:
            check(a["id"] not in self.ids, f"report.html: duplicate id '{a['id']}'")
            self.ids.add(a["id"])
        if tag in ("link", "img", "iframe", "object", "embed", "audio", "video", "source") or "src" in a:
            self.external.append(tag)
        href = a.get("href") or a.get("xlink:href")
        if href and not href.startswith("#"):
            self.external.append(href)
        self._in_data = tag == "script" and a.get("id") == "motion-data"

    def handle_data(self, data):
        if self._in_data:
            self.data = (self.data or "") + data

    def handle_endtag(self, tag):
        self._in_data = False


def check_report(text, status):
    page = Page()
    page.feed(text)
    check(not page.external, f"report.html: references outside the page: {page.external}")
    rest = text.replace("http://www.w3.org/2000/svg", "")
    check(not re.search(r"https?:|//[a-z0-9.-]+\.[a-z]{2,}/", rest), "report.html: a URL")
    for part in ("stage", "play", "time", "clock", "verdict", "errors", "motion-data"):
        check(part in page.ids, f"report.html: no #{part}")
    try:
        data = json.loads(page.data or "")
        check(isinstance(data.get("frames"), list), "report.html: frame data")
        if status == "success":
            check(len(data["frames"]) > 100 and data["duration"] > 0, "report.html: frames of the motion")
    except json.JSONDecodeError as e:
        check(False, f"report.html: frame data is not JSON ({e})")
    for svg in re.findall(r"<svg .*?</svg>", text, re.S):
        try:
            ET.fromstring(svg)
        except ET.ParseError as e:
            check(False, f"report.html: an inline figure is not well-formed ({e})")
    check(f'data-status="{status}"' in text, "report.html: the status")


def main():
    if len(sys.argv) < 2:
        print(__doc__)
        return 2
    out = Path(sys.argv[1])
    if "--study" in sys.argv[2:]:
        root = check_svg("study.svg", (out / "study.svg").read_text())
        if root is not None:
            runs = len(by_class(root, "run")) + len(by_class(root, "run-failed"))
            rows = len((out / "study.csv").read_text().splitlines()) - 1
            check(runs == rows, f"study.svg: {runs} runs drawn, {rows} in study.csv")
    else:
        result = json.loads((out / "result.json").read_text())
        status = result["status"]
        dof = len(result["trajectory"]["peak"]["velocity"]) if status == "success" else None
        motion = check_svg("motion.svg", (out / "motion.svg").read_text())
        if motion is not None:
            check_motion(motion, status == "success")
        search = check_svg("search.svg", (out / "search.svg").read_text())
        if search is not None:
            check(len(by_class(search, "escape")) == (result["path"]["escape_generation"] is not None) +
                  (result["trajectory"].get("escape") is not None), "search.svg: an escape line per escape")
        if status == "success":
            joints = check_svg("joints.svg", (out / "joints.svg").read_text())
            if joints is not None:
                check_joints(joints, dof)
        else:
            check(not (out / "joints.svg").exists(), "joints.svg written without a trajectory")
        check_report((out / "report.html").read_text(), status)
    for f in failures:
        print("FAIL", f)
    print(f"{out}: {'figures check out' if not failures else str(len(failures)) + ' problems'}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
