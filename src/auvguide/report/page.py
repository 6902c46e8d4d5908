"""The HTML page around a report: Plotly's JavaScript inlined, so the file opens offline.

Figures are plain Plotly JSON (data + layout dicts) written by this package; the
plotly Python package is used only for the copy of plotly.min.js it ships (its
Python side is never imported, which keeps a run's report cheap to write).
"""

import html
import json
from functools import lru_cache
from importlib.util import find_spec
from pathlib import Path

import numpy as np

from ..io import atomic_file

STYLE = """
body { font: 14px/1.4 system-ui, sans-serif; margin: 0 auto; max-width: 1280px; padding: 0 16px 32px; color: #222; }
h1 { font-size: 20px; margin: 16px 0 4px; } h2 { font-size: 16px; margin: 20px 0 6px; }
.note { color: #666; font-size: 12px; }
table { border-collapse: collapse; font-size: 13px; }
td, th { padding: 2px 10px; border-bottom: 1px solid #ddd; text-align: right; }
th:first-child, td:first-child { text-align: left; }
.ok { color: #1a7f37; } .bad { color: #c62828; font-weight: 600; }
.row { display: flex; flex-wrap: wrap; gap: 24px; align-items: flex-start; }
.controls { display: flex; gap: 12px; align-items: center; margin: 6px 0; }
.controls input[type=range] { flex: 1; }
pre { background: #f6f6f6; padding: 8px; overflow: auto; max-height: 360px; font-size: 12px; }
"""


@lru_cache(maxsize=1)
def plotly_js():
    """plotly.min.js (UTF-8 bytes) from the installed plotly package."""
    spec = find_spec("plotly")
    if spec is None or not spec.submodule_search_locations:
        raise RuntimeError("the HTML report needs the plotly package (pip install plotly)")
    path = Path(next(iter(spec.submodule_search_locations))) / "package_data" / "plotly.min.js"
    return path.read_bytes()


def numbers(a, decimals):
    """A float array as a JSON-ready list rounded to `decimals`; non-finite values become null."""
    a = np.round(np.asarray(a, dtype=float), decimals)
    if np.isfinite(a).all():
        return a.tolist()
    return [v if np.isfinite(v) else None for v in a.tolist()]


def grid(n, cols, gap_x=0.08, gap_y=0.1):
    """Domains of n panels in a grid of cols columns, row by row from the top: [(x domain,
    y domain)], every one inside [0, 1] and none overlapping another (gaps in paper fractions,
    shrunk when there are many rows)."""
    if n <= 0:
        return []
    cols = max(1, min(cols, n))
    rows = -(-n // cols)
    gap_y = min(gap_y, 0.5 / rows) if rows > 1 else 0.0
    gap_x = gap_x if cols > 1 else 0.0
    w = (1.0 - gap_x * (cols - 1)) / cols
    h = (1.0 - gap_y * (rows - 1)) / rows
    out = []
    for k in range(n):
        r, c = divmod(k, cols)
        x0 = c * (w + gap_x)
        top = 1.0 - r * (h + gap_y)
        out.append(([round(x0, 6), round(min(x0 + w, 1.0), 6)], [round(max(top - h, 0.0), 6), round(top, 6)]))
    return out


def to_json(value):
    """JSON safe to put inside a <script> element."""
    return json.dumps(value, separators=(",", ":"), allow_nan=False).replace("</", "<\\/")


def table(header, rows, classes=None):
    """An HTML table; cells are escaped. classes: per row, a CSS class for its last cell."""
    head = "".join(f"<th>{html.escape(str(h))}</th>" for h in header)
    body = []
    for k, row in enumerate(rows):
        cells = [html.escape(str(c)) for c in row]
        cls = classes[k] if classes else ""
        tds = "".join(f"<td>{c}</td>" for c in cells[:-1]) + f'<td class="{cls}">{cells[-1]}</td>'
        body.append(f"<tr>{tds}</tr>")
    return f"<table><thead><tr>{head}</tr></thead><tbody>{''.join(body)}</tbody></table>"


def write_page(path, title, body, data, script):
    """Write the page atomically: body HTML, `const DATA = data;` and script, after plotly.js."""
    head = (
        f'<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
        f"<title>{html.escape(title)}</title><style>{STYLE}</style><script>"
    )
    tail = f"</script></head><body>{body}<script>const DATA = {to_json(data)};\n{script}</script></body></html>\n"
    path = Path(path)
    with atomic_file(path, "wb") as f:
        f.write(head.encode())
        f.write(plotly_js())
        f.write(tail.encode())
    return path
