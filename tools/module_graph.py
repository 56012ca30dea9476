"""The engine's module graph, from its imports: what imports what, the cycles, the imports made
inside functions, private names used across modules and the modules over the size bar.

    .venv/bin/python tools/module_graph.py            # the report on stdout
    .venv/bin/python tools/module_graph.py --write    # also docs/architecture.md (a Mermaid drawing)

Edges are the engine's relative imports; module-level and function-level ones are told apart
(a function-level import hides a dependency from the file's top). Read from the source (ast),
nothing is imported.
"""

import argparse
import ast
import os
import sys
from collections import defaultdict

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ENGINE = os.path.join(ROOT, "gcp_plugin")
SIZE_BAR = 500


def modules():
    """{dotted name relative to gcp_plugin: path}"""
    out = {}
    for folder, dirs, files in os.walk(ENGINE):
        dirs[:] = sorted(d for d in dirs if d != "__pycache__")
        for name in sorted(files):
            if name.endswith(".py"):
                rel = os.path.relpath(os.path.join(folder, name), ENGINE)[:-3].replace(os.sep, ".")
                out[rel[:-9] if rel.endswith(".__init__") else rel] = os.path.join(folder, name)
    return out


def _target(mod: str, node: ast.ImportFrom, known) -> list:
    """The engine modules an ImportFrom names (a package's submodules when imported by name)."""
    is_pkg = os.path.basename(known[mod]) == "__init__.py"
    base = mod.split(".") if is_pkg else mod.split(".")[:-1]
    base = base[:len(base) - (node.level - 1)] if node.level > 1 else base
    stem = ".".join([p for p in base if p] + ([node.module] if node.module else []))
    found = []
    for alias in node.names:
        sub = f"{stem}.{alias.name}" if stem else alias.name
        if sub in known:
            found.append(sub)
        elif stem in known:
            found.append(stem)
    return sorted(set(found))


def graph(known):
    top, inner, private = defaultdict(set), defaultdict(set), []
    sizes = {}
    for mod, path in known.items():
        with open(path, encoding="utf-8") as fh:
            src = fh.read()
        sizes[mod] = src.count("\n")
        tree = ast.parse(src)
        module_level = {id(n) for n in tree.body}
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom) and node.level > 0:
                for t in _target(mod, node, known):
                    if t != mod:
                        (top if id(node) in module_level else inner)[mod].add(t)
                for alias in node.names:
                    if alias.name.startswith("_") and not alias.name.startswith("__"):
                        private.append((mod, alias.name, node.lineno))
    return top, inner, private, sizes


def cycles(edges):
    """Strongly connected components with more than one module (Tarjan)."""
    index, low, stack, on, out = {}, {}, [], set(), []
    counter = [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in sorted(edges.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    sys.setrecursionlimit(10000)
    for v in sorted(edges):
        if v not in index:
            visit(v)
    return out


def mermaid(known, top) -> str:
    lines = ["```mermaid", "graph TD"]
    for mod in sorted(known):
        for t in sorted(top.get(mod, ())):
            lines.append(f"    {mod.replace('.', '_')}[{mod}] --> {t.replace('.', '_')}[{t}]")
    lines.append("```")
    return "\n".join(lines)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--write", action="store_true", help="write docs/architecture.md")
    args = ap.parse_args()
    known = modules()
    top, inner, private, sizes = graph(known)
    both = {m: top.get(m, set()) | inner.get(m, set()) for m in known}
    report = [f"{len(known)} engine modules"]
    report.append(f"import cycles (module-level imports): {cycles(top) or 'none'}")
    report.append(f"import cycles (function-level imports counted too): {cycles(both) or 'none'}")
    n_inner = sum(len(v) for v in inner.values())
    report.append(f"engine modules imported inside functions: {n_inner} edges in "
                  f"{len([m for m in inner if inner[m]])} modules")
    for mod in sorted(inner):
        if inner[mod] - top.get(mod, set()):
            report.append(f"  {mod}: {', '.join(sorted(inner[mod] - top.get(mod, set())))}")
    report.append(f"private names imported across modules: {len(private)}")
    for mod, name, line in private:
        report.append(f"  {mod}:{line} {name}")
    big = sorted(((s, m) for m, s in sizes.items() if s > SIZE_BAR), reverse=True)
    report.append(f"modules over {SIZE_BAR} lines: " + (", ".join(f"{m} ({s})" for s, m in big) or "none"))
    print("\n".join(report))
    if args.write:
        os.makedirs(os.path.join(ROOT, "docs"), exist_ok=True)
        with open(os.path.join(ROOT, "docs", "architecture.md"), "w", encoding="utf-8") as fh:
            fh.write("# The engine's modules\n\nGenerated by `tools/module_graph.py --write` from the imports at the "
                     "top of each module of `gcp_plugin/` (an arrow: imports). Do not edit by hand.\n\n")
            fh.write(mermaid(known, top) + "\n\n```\n" + "\n".join(report) + "\n```\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
