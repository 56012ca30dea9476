"""Collect the plugin's translatable strings into a Qt Linguist .ts file (`make translations`).

pylupdate5 only sees literals written inside tr() calls; most of ours reach tr() through a
variable (the NAME/GROUP/HELP class attributes and the help texts of ``GcpAlgorithm.add``, which
``GcpAlgorithm`` translates at run time). This AST walk collects, with the context
``QCoreApplication.translate`` receives at run time:

- ``self.tr("...")`` in a class: the class name (``GcpAlgorithm.tr`` uses ``type(self).__name__``);
- ``tr("...")`` (``processing.base.tr``): its ``context`` argument, default ``GcpDetect``;
- ``QCoreApplication.translate("ctx", "...")``: ``ctx``;
- the second argument of ``self.add(param, "...")``: the class name;
- the ``NAME``, ``GROUP`` and ``HELP`` class attributes of every ``GcpAlgorithm`` subclass, and every
  ``*_HELP`` and ``*_LABEL`` one (the help texts and labels of the shared parameter groups,
  ``processing/params.py``), its own or inherited, from GcpAlgorithm or from a mixin;
- the option list of ``QgsProcessingParameterEnum(name, description, options)`` (a list literal,
  a module-level list of literals, or a comprehension over one): the class name.

A string written in a class that algorithms inherit (a parameter-group mixin such as
``params.TargetParameters``, or a shared base) is translated at run time in the context of the
algorithm running it (``type(self).__name__``): it is collected for every algorithm below that class,
never under the mixin's own name.

Usage: python tools/extract_strings.py [-o i18n/gcp_detect_en.ts] [--language en] [PATH ...]
"""

import argparse
import ast
import os
import sys
import xml.etree.ElementTree as ET

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_PATHS = ["processing", "review", "plugin.py", "__init__.py"]
DEFAULT_CONTEXT = "GcpDetect"  # processing.base.tr
BASE_CLASS = "GcpAlgorithm"
CLASS_ATTRS = ("NAME", "GROUP", "HELP")
ATTR_SUFFIXES = ("_HELP", "_LABEL")  # the shared parameters' help texts and labels (processing/params.py)


def _translated_attr(name: str) -> bool:
    return name in CLASS_ATTRS or name.endswith(ATTR_SUFFIXES)


def _text(node):
    """The string of a literal (implicit concatenation is one Constant; "a" + "b" is folded)."""
    if isinstance(node, ast.Constant) and isinstance(node.value, str):
        return node.value
    if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Add):
        left, right = _text(node.left), _text(node.right)
        if left is not None and right is not None:
            return left + right
    return None


def _files(paths):
    for path in paths:
        full = path if os.path.isabs(path) else os.path.join(ROOT, path)
        if os.path.isfile(full):
            yield full
            continue
        for dirpath, dirnames, filenames in os.walk(full):
            dirnames[:] = sorted(d for d in dirnames if d != "__pycache__")
            yield from (os.path.join(dirpath, f) for f in sorted(filenames) if f.endswith(".py"))


class _Collector(ast.NodeVisitor):
    def __init__(self, path, tree, classes, out):
        self.path, self.out = path, out
        self.algorithm_classes, self.runtime_contexts = classes
        self.classes = []
        self.module_lists = {}
        for node in tree.body:  # module-level NAME = ["...", ...]
            if isinstance(node, ast.Assign) and isinstance(node.value, (ast.List, ast.Tuple)):
                items = [_text(e) for e in node.value.elts]
                if items and all(i is not None for i in items):
                    for target in node.targets:
                        if isinstance(target, ast.Name):
                            self.module_lists[target.id] = (items, node.value.elts)

    def add(self, context, text, node):
        if text and text.strip():
            for ctx in self.runtime_contexts.get(context, (context,)):
                self.out.setdefault(ctx, {}).setdefault(text, []).append((self.path, node.lineno))

    @property
    def context(self):
        return self.classes[-1].name if self.classes else DEFAULT_CONTEXT

    def visit_ClassDef(self, node):  # noqa: N802 (ast's name)
        self.classes.append(node)
        if node.name in self.algorithm_classes:  # own or inherited (GcpAlgorithm.GROUP, a mixin's *_HELP) ones
            for attr in sorted(self.algorithm_classes[node.name]):
                text, rel, stmt = self.algorithm_classes[node.name][attr]
                self.out.setdefault(node.name, {}).setdefault(text, []).append((rel, stmt.lineno))
        self.generic_visit(node)
        self.classes.pop()

    def _options(self, node):
        if isinstance(node, (ast.List, ast.Tuple)):
            for elt in node.elts:
                self.add(self.context, _text(elt), elt)
        elif isinstance(node, ast.Name) and node.id in self.module_lists:
            for text, elt in zip(*self.module_lists[node.id]):
                self.add(self.context, text, elt)
        elif isinstance(node, ast.ListComp) and len(node.generators) == 1:
            self._options(node.generators[0].iter)

    def visit_Call(self, node):  # noqa: N802 (ast's name)
        func = node.func
        args = node.args
        is_self = isinstance(func, ast.Attribute) and isinstance(func.value, ast.Name) and func.value.id == "self"
        if is_self and func.attr == "tr" and args:
            self.add(self.context, _text(args[0]), node)
        elif isinstance(func, ast.Name) and func.id == "tr" and args:
            ctx = _text(args[1]) if len(args) > 1 else None
            for kw in node.keywords:
                if kw.arg == "context":
                    ctx = _text(kw.value)
            self.add(ctx or DEFAULT_CONTEXT, _text(args[0]), node)
        elif isinstance(func, ast.Attribute) and func.attr == "translate" and len(args) >= 2:
            ctx = _text(args[0])
            if ctx:
                self.add(ctx, _text(args[1]), node)
        elif is_self and func.attr == "add" and len(args) >= 2:
            self.add(self.context, _text(args[1]), args[1])
        name = func.id if isinstance(func, ast.Name) else func.attr if isinstance(func, ast.Attribute) else ""
        if name == "QgsProcessingParameterEnum":
            options = args[2] if len(args) > 2 else next((k.value for k in node.keywords if k.arg == "options"), None)
            if options is not None:
                self._options(options)
        self.generic_visit(node)


def _class_attrs(rel, node):
    attrs = {}
    for stmt in node.body:
        if isinstance(stmt, ast.Assign) and len(stmt.targets) == 1 and isinstance(stmt.targets[0], ast.Name):
            text = _text(stmt.value)
            if _translated_attr(stmt.targets[0].id) and text is not None:
                attrs[stmt.targets[0].id] = (text, rel, stmt)
    return attrs


def _algorithm_classes(parsed):
    """({class name: {attr: (text, path, node)}} for GcpAlgorithm's subclasses (transitively) across the
    scanned files that no scanned class derives from (the algorithms), {class name: its runtime contexts}).

    An attribute a class does not set is inherited from its bases in Python's order (the first base
    that sets it wins), mixins included. The runtime contexts of a class that algorithms inherit (a
    mixin, a shared base) are those algorithms; of any other class, its own name."""
    classes = {}
    for rel, tree in parsed:
        for node in ast.walk(tree):
            if isinstance(node, ast.ClassDef):
                parents = [b.id if isinstance(b, ast.Name) else getattr(b, "attr", "") for b in node.bases]
                classes[node.name] = (parents, _class_attrs(rel, node))

    def ancestors(name, seen=()):
        """``name`` and every scanned class it derives from, nearest first."""
        if name not in classes or name in seen:
            return []
        found = [name]
        for parent in classes[name][0]:
            found += [a for a in ancestors(parent, (*seen, name)) if a not in found]
        return found

    def resolve(name):
        merged = {}
        for ancestor in reversed(ancestors(name)):  # the farthest first: nearer classes override
            merged.update(classes[ancestor][1])
        return merged

    derived = {parent for parents, _ in classes.values() for parent in parents}
    algorithms = [name for name in classes
                  if name != BASE_CLASS and name not in derived and BASE_CLASS in ancestors(name)]
    out = {name: {k: v for k, v in resolve(name).items() if v[0].strip()} for name in algorithms}
    contexts = {}
    for name in algorithms:
        for ancestor in ancestors(name):
            contexts.setdefault(ancestor, []).append(name)
    return out, {name: sorted(found) for name, found in contexts.items()}


def extract(paths=DEFAULT_PATHS):
    """{context: {source text: [(path relative to the root, line), ...]}}"""
    parsed = []
    for path in _files(paths):
        with open(path, encoding="utf-8") as fh:
            parsed.append((os.path.relpath(path, ROOT), ast.parse(fh.read(), path)))
    algorithms = _algorithm_classes(parsed)
    out = {}
    for rel, tree in parsed:
        _Collector(rel, tree, algorithms, out).visit(tree)
    return out


def write_ts(messages, path, language="en"):
    """A TS 2.1 file as Qt Linguist / lrelease read it; locations relative to the .ts file."""
    ts = ET.Element("TS", version="2.1", language=language, sourcelanguage="en")
    ts_dir = os.path.dirname(os.path.abspath(path))
    for context in sorted(messages):
        ctx = ET.SubElement(ts, "context")
        ET.SubElement(ctx, "name").text = context
        entries = sorted(messages[context].items(), key=lambda kv: (kv[1][0], kv[0]))
        for source, locations in entries:
            msg = ET.SubElement(ctx, "message")
            for rel, line in sorted(set(locations)):
                filename = os.path.relpath(os.path.join(ROOT, rel), ts_dir).replace(os.sep, "/")
                ET.SubElement(msg, "location", filename=filename, line=str(line))
            ET.SubElement(msg, "source").text = source
            ET.SubElement(msg, "translation", type="unfinished")
    ET.indent(ts, space="    ")
    os.makedirs(ts_dir, exist_ok=True)
    body = ET.tostring(ts, encoding="unicode")
    tmp = path + ".part"
    with open(tmp, "w", encoding="utf-8", newline="\n") as fh:
        fh.write('<?xml version="1.0" encoding="utf-8"?>\n<!DOCTYPE TS>\n' + body + "\n")
    os.replace(tmp, path)
    return path


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("paths", nargs="*", default=DEFAULT_PATHS)
    ap.add_argument("-o", "--output", default=os.path.join(ROOT, "i18n", "gcp_detect_en.ts"))
    ap.add_argument("--language", default="en")
    args = ap.parse_args(argv)
    messages = extract(args.paths)
    write_ts(messages, args.output, args.language)
    n = sum(len(v) for v in messages.values())
    print(f"{args.output}: {n} strings in {len(messages)} contexts")
    return 0


if __name__ == "__main__":
    sys.exit(main())
