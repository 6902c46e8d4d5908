"""The package's import graph: no circle (through a module's lazy ``__getattr__`` too), and no
import from a lower layer to a higher one (docs/model.md §9). Read from the source with ast,
every import statement counted, those inside functions too."""

import ast
from pathlib import Path

import auvguide

ROOT = Path(auvguide.__file__).parent

LAYERS = [
    ("bottom", ["auvguide._version", "auvguide.errors", "auvguide.fields"]),
    ("core", ["auvguide.core"]),
    (
        "files",
        [
            "auvguide.io",
            "auvguide.datafile",
            "auvguide.signals",
            "auvguide.plugins",
            "auvguide.run_folder",
            "auvguide.ocean",
        ],
    ),
    ("vehicles", ["auvguide.vehicles", "auvguide.sensors"]),
    ("missions", ["auvguide.missions"]),
    (
        "runs",
        [
            "auvguide.sim",
            "auvguide.results",
            "auvguide.batch",
            "auvguide.batch_lanes",
            "auvguide.open_loop",
            "auvguide.path_following",
            "auvguide.navigation",
        ],
    ),
    ("studies", ["auvguide.campaign", "auvguide.compare", "auvguide.tune", "auvguide.bench"]),
    ("outputs", ["auvguide.plots", "auvguide.report", "auvguide.animate", "auvguide.interop"]),
    ("commands", ["auvguide.commands", "auvguide.cli"]),
    ("api", ["auvguide"]),
]
ALLOWED_UPWARD = {
    ("auvguide.results", "auvguide.plots"): "Result.plot: the figure set in a notebook (docs/model.md §9)",
    ("auvguide.results", "auvguide.interop.mcap_export"): "Result.to_mcap: the run for Foxglove (docs/interop.md)",
    ("auvguide.batch", "auvguide.plots.overlay"): "Runs.plot: a batch's trajectories overlaid (docs/guide.md)",
}
"""The documented conveniences: a Result method that imports an output writer when it is called.
They are the only upward imports, and the import graph without them has no circle."""


def modules():
    out = {}
    for path in ROOT.rglob("*.py"):
        parts = path.relative_to(ROOT.parent).with_suffix("").parts
        name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        out[name] = path
    return out


def imports(name, path, known):
    """The package modules that module name imports (a lazy __getattr__'s names included)."""
    tree = ast.parse(path.read_text())
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - (node.level - 1)]
                target = ".".join(base + ([node.module] if node.module else []))
            elif (node.module or "").startswith("auvguide"):
                target = node.module
            else:
                continue
            for alias in node.names:
                full = f"{target}.{alias.name}"
                found.add(full if full in known else target)
        elif isinstance(node, ast.Import):
            found.update(a.name for a in node.names if a.name.startswith("auvguide"))
    if any(isinstance(n, ast.FunctionDef) and n.name == "__getattr__" for n in tree.body):
        found.update(
            f"{name}.{n.value}"
            for n in ast.walk(tree)
            if isinstance(n, ast.Constant) and isinstance(n.value, str) and f"{name}.{n.value}" in known
        )
    return {m for m in found if m in known and m != name}


def graph():
    known = modules()
    return {
        name: {t for t in imports(name, path, known) if (name, t) not in ALLOWED_UPWARD} for name, path in known.items()
    }


def layer(name):
    best = None
    for rank, (_, prefixes) in enumerate(LAYERS):
        for prefix in prefixes:
            inside = name == prefix or (prefix != "auvguide" and name.startswith(prefix + "."))
            if inside and (best is None or len(prefix) > best[1]):
                best = (rank, len(prefix))
    assert best is not None, f"{name} is in no layer: add it to LAYERS"
    return best[0]


def test_no_import_circle():
    g = graph()
    index, low, on, stack, circles = {}, {}, set(), [], []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in g[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            part = []
            while True:
                w = stack.pop()
                on.discard(w)
                part.append(w)
                if w == v:
                    break
            if len(part) > 1:
                circles.append(sorted(part))

    for v in sorted(g):
        if v not in index:
            visit(v)
    assert not circles, circles


def test_nothing_imports_upward():
    upward = [(a, b) for a, targets in graph().items() for b in targets if layer(b) > layer(a)]
    assert not upward, upward


def test_core_reads_no_files():
    """core/ has no I/O: no open(), no file or YAML module (jit.py alone reads core's own
    sources, for the kernel cache's digest)."""
    for path in (ROOT / "core").rglob("*.py"):
        if path.name == "jit.py":
            continue
        source = path.read_text()
        for word in ("open(", "import yaml", "pathlib", "read_text", "json."):
            assert word not in source, (path.name, word)
