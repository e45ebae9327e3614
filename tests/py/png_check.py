"""What the picture tests read off a PNG, without the code that drew it: its size, whether anything is
drawn, and the number of panels, counted as the dark rectangular frames (matplotlib's axes spines) in the
image. Used by tests/py/test_plot_*.py; not a CTest test itself (no test_ prefix)."""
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
    """Number of axes frames: rectangles whose four sides are dark lines at least min_side pixels long.
    A frame is found from its top side: a dark horizontal run, nothing dark above its corners, with dark
    vertical runs going down from both ends to a matching bottom side. Data lines and grids do not close
    such a rectangle."""
    _, _, grey = load(path)
    d = grey < dark
    found = []
    for y in range(d.shape[0]):
        for x0, x1 in _runs(d[y], min_side):
            # A top side has nothing dark above its corners (a line across an axes meets the side spines).
            if y > 0 and (d[y - 1, x0] or d[y - 1, x1 - 1]):
                continue
            left, right = d[y:, x0], d[y:, x1 - 1]
            down = min(_first_gap(left), _first_gap(right))
            if down < min_side:
                continue
            yb = y + down - 1
            if np.mean(d[yb, x0:x1]) < 0.9:
                continue
            if any(abs(x0 - a) <= 3 and abs(x1 - b) <= 3 and abs(y - c) <= 3 for a, b, c in found):
                continue
            found.append((x0, x1, y))
    return len(found)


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
