"""What the picture tests read off a PNG, without the code that drew it: its size, whether anything is
drawn, and the number of panels, counted as the dark rectangular frames (matplotlib's axes spines) in the
image. Used by tests/py/test_plot_*.py; not a CTest test itself (no test_ prefix)."""
import sys

import matplotlib.image
import numpy as np


def load(path):
    """(height, width, grey levels in 0..1) of a PNG."""
    img = matplotlib.image.imread(path)
    rgb = img[..., :3] if img.ndim == 3 else np.dstack([img] * 3)
    grey = rgb.mean(axis=2)
    return grey.shape[0], grey.shape[1], grey


def ink(grey):
    """Share of pixels that are not white background."""
    return float(np.mean(grey < 0.97))


def _runs(mask, min_length):
    """[(start, end)] of the runs of True in a 1-D mask at least min_length long (end exclusive)."""
    padded = np.concatenate([[False], mask, [False]])
    d = np.diff(padded.astype(np.int8))
    starts, ends = np.flatnonzero(d == 1), np.flatnonzero(d == -1)
    return [(s, e) for s, e in zip(starts, ends) if e - s >= min_length]


def panels(path, dark=0.35, min_side=40):
    """Number of axes frames in the PNG (see frames)."""
    return len(frames(path, dark, min_side))


def frames(path, dark=0.35, min_side=40):
    """[(x0, x1, y0, y1)] pixel boxes of the axes frames: rectangles whose four sides are dark lines at
    least min_side pixels long. A frame is found from its top side: a dark horizontal run, nothing dark above
    its corners, with dark
    vertical runs going down from both ends to a matching bottom side. Data lines and grids do not close
    such a rectangle."""
    img = matplotlib.image.imread(path)
    rgb = img[..., :3] if img.ndim == 3 else np.dstack([img] * 3)
    d = rgb.max(axis=2) < dark  # black and dark grey only: a dense coloured trace is not a frame
    found = []
    for y in range(d.shape[0]):
        for r0, r1 in _runs(d[y], min_side):
            # The corners: the outermost columns near the run's ends from which a side goes down (a tick mark
            # at a corner lengthens the run by a few pixels).
            xs = [x for x in list(range(r0, min(r0 + 12, r1))) + list(range(max(r1 - 12, r0), r1))
                  if _first_gap(d[y:, x]) >= min_side]
            if not xs:
                continue
            x0, x1 = min(xs), max(xs) + 1
            if x1 - x0 < min_side:
                continue
            # A top side has nothing dark just above its corners (a line across an axes meets the side spines,
            # which go on above it; a spine's own end may stick out by a pixel or two).
            if y >= 3 and (d[y - 3:y, x0].all() or d[y - 3:y, x1 - 1].all()):
                continue
            down = min(_first_gap(d[y:, x0]), _first_gap(d[y:, x1 - 1]))
            # The bottom side: the lowest full row near the end of the sides (tick marks at a corner
            # continue the side downwards by a few pixels).
            yb = next((r for r in range(y + down - 1, max(y + min_side, y + down - 25) - 1, -1)
                       if np.mean(d[r, x0:x1]) >= 0.9), None)
            if yb is None:
                continue
            if any(abs(x0 - a) <= 3 and abs(x1 - b) <= 3 and abs(y - c) <= 3 for a, b, c, _ in found):
                continue
            found.append((x0, x1, y, yb))
    return found


def _first_gap(column):
    """Length of the leading run of True in a column (a vertical side allows 1-px antialiasing gaps)."""
    n = 0
    misses = 0
    for v in column:
        if v:
            n += 1 + misses
            misses = 0
        else:
            misses += 1
            if misses > 1:
                break
    return n


def check(path, min_width=600, min_height=400, expected_panels=None, min_ink=0.01):
    """[failure messages] for a picture: at least min_width x min_height pixels, at least min_ink of the
    pixels drawn, and expected_panels frames when given. Prints what it measured."""
    h, w, grey = load(path)
    n = panels(path)
    share = ink(grey)
    print(f"     {path}: {w} x {h} px, {100 * share:.1f} % ink, {n} panels")
    bad = []
    if w < min_width or h < min_height:
        bad.append(f"{path}: {w} x {h} px, expected at least {min_width} x {min_height}")
    if share < min_ink:
        bad.append(f"{path}: {100 * share:.2f} % of the pixels drawn: blank")
    if expected_panels is not None and n != expected_panels:
        bad.append(f"{path}: {n} panels, expected {expected_panels}")
    return bad


def colour_extent(path, box, colour, tolerance=0.08):
    """Width (pixels) over which a line colour (r, g, b in 0..1) is drawn inside box = (x0, x1, y0, y1)."""
    img = matplotlib.image.imread(path)[..., :3]
    x0, x1, y0, y1 = box
    part = img[y0 + 2:y1 - 1, x0 + 2:x1 - 1]
    hit = np.all(np.abs(part - np.asarray(colour)) < tolerance, axis=2)
    cols = np.flatnonzero(hit.any(axis=0))
    return int(cols[-1] - cols[0] + 1) if cols.size else 0


def edge_blank(path, columns=2):
    """True when the leftmost and rightmost pixel columns are background: no title or label runs off the
    picture."""
    _, _, grey = load(path)
    return bool(np.all(grey[:, :columns] > 0.97) and np.all(grey[:, -columns:] > 0.97))


def svg_text(path):
    """The text pieces of an SVG written with svg.fonttype none (matplotlib splits mathtext into pieces),
    non-breaking spaces as spaces."""
    import re
    s = open(path, encoding="utf-8").read()
    s = s[s.find("</metadata>"):] if "</metadata>" in s else s
    s = re.sub(r"<style.*?</style>", "", s, flags=re.S)
    return [t.strip().replace("\xa0", " ") for t in re.sub(r"<[^>]+>", "\n", s).split("\n") if t.strip()]


class ToolRun:
    """What a tool run gave: returncode, stdout, stderr (as subprocess.CompletedProcess names them)."""

    def __init__(self, returncode, stdout, stderr):
        self.returncode, self.stdout, self.stderr = returncode, stdout, stderr


def run_tool(tool, args, svg_dir=None):
    """Runs tools/<tool> as `/usr/bin/python3 tools/<tool> ARGS` would, in this process (matplotlib is
    imported once for all the pictures of a test, not once per picture); with svg_dir the text of an SVG
    output stays text (svg.fonttype none). Returns a ToolRun."""
    import contextlib
    import io
    import os
    import runpy
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    tools = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools")
    if tools not in sys.path:
        sys.path.insert(0, tools)
    out, err = io.StringIO(), io.StringIO()
    argv, code = sys.argv, 0
    sys.argv = [tool] + list(args)
    try:
        with matplotlib.rc_context({"svg.fonttype": "none"} if svg_dir else {}), \
                contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            runpy.run_path(os.path.join(tools, tool), run_name="__main__")
    except SystemExit as e:
        code = e.code if isinstance(e.code, int) else (0 if e.code is None else 1)
        if not isinstance(e.code, int) and e.code is not None:
            err.write(str(e.code))
    except Exception as e:  # a traceback is a failed run, reported by the test
        code = 1
        err.write(f"{type(e).__name__}: {e}")
    finally:
        sys.argv = argv
        plt.close("all")
    return ToolRun(code, out.getvalue(), err.getvalue())


class Checks:
    """The bookkeeping the picture tests share: `checks(ok, what)` prints ok/FAIL and remembers failures;
    run() a command that must exit 0; png() a picture's size, ink, panels and edges; picture() a tool's
    PNG and, with svg=PATH, the text of the same picture as SVG; exit_code() at the end."""

    def __init__(self):
        self.failures = []

    def __call__(self, ok, what):
        print(("ok   " if ok else "FAIL ") + what)
        if not ok:
            self.failures.append(what)

    def run(self, cmd):
        import os
        import subprocess
        r = subprocess.run(cmd, capture_output=True, text=True)
        last = r.stderr.strip().replace("\r", "\n").splitlines()[-1:] if r.returncode else []
        self(r.returncode == 0, " ".join(os.path.basename(c) for c in cmd[:3]) + f" exits 0 {last}")
        return r

    def png(self, png, panels):
        import os
        bad = check(png, expected_panels=panels)
        self(not bad, f"{os.path.basename(png)}: " + ("; ".join(bad) or f"{panels} panels, drawn"))
        self(edge_blank(png), f"{os.path.basename(png)}: nothing cut off at the left or right edge")

    def picture(self, tool, args, panels, svg=None):
        """Runs tools/<tool> on args, checks the PNG it prints; returns (PNG path, SVG text pieces)."""
        import os
        r = run_tool(tool, args)
        self(r.returncode == 0, f"{tool} {' '.join(os.path.basename(a) for a in args)} exits 0 "
             f"{r.stderr.strip()[-300:]}")
        png = r.stdout.strip().splitlines()[-1] if r.stdout.strip() else None
        if png:
            self.png(png, panels)
        text = []
        if svg:
            s = run_tool(tool, [args[0], "-o", svg] + list(args[1:]), svg_dir=os.path.dirname(svg))
            self(s.returncode == 0, f"{tool} as SVG exits 0 {s.stderr.strip()[-200:]}")
            text = svg_text(svg) if os.path.exists(svg) else []
        return png, text

    def exit_code(self):
        print(f"{len(self.failures)} failure(s)")
        return 1 if self.failures else 0
