#!/usr/bin/env python3
"""Include layers of DryCell's own code (docs/architecture.md).

Fails (exit 1, naming the files) when
  - units include each other in a cycle (a unit is a .hpp with its .cpp:
    io/checkpoint.cpp -> io/case_runner.hpp -> ... -> io/checkpoint.hpp is one);
  - a folder includes a layer it must not: model/ only itself; io/ the model;
    driver/ the model and io/; validation/ and bench/ the model and io/;
    app/ the model, io/ and the driver; tests/ anything.
Usage: check_includes.py [REPO_ROOT]
       check_includes.py --self-test   (a made-up tree with a cycle and a wrong layer must fail)
"""
import os
import re
import sys

LAYERS = {  # folder -> the folders its files may include
    "model": {"model"},
    "io": {"model", "io"},
    "driver": {"model", "io", "driver"},
    "validation": {"model", "io", "validation"},
    "bench": {"model", "io", "bench"},
    "app": {"model", "io", "driver", "app"},
    "tests": {"model", "io", "driver", "validation", "bench", "app", "tests"},
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def sources(root):
    for top in LAYERS:
        for d, _, files in os.walk(os.path.join(root, top)):
            for f in files:
                if f.endswith((".hpp", ".cpp", ".h")):
                    yield os.path.relpath(os.path.join(d, f), root)


def resolve(root, src, inc):
    """The project file an #include names (beside the includer, then from the root), or None."""
    for base in (os.path.dirname(src), ""):
        p = os.path.normpath(os.path.join(base, inc))
        if os.path.isfile(os.path.join(root, p)):
            return p
    return None


def unit(path):
    return os.path.splitext(path)[0]


def self_test():
    import tempfile
    with tempfile.TemporaryDirectory() as root:
        tree = {
            "io/a.hpp": '#include "model/x.hpp"\n',
            "io/a.cpp": '#include "a.hpp"\n#include "b.hpp"\n',
            "io/b.hpp": "",
            "io/b.cpp": '#include "b.hpp"\n#include "a.hpp"\n',  # io/a <-> io/b through the .cpp files
            "model/x.hpp": '#include "io/b.hpp"\n',               # the model reaching up into io/
        }
        for rel, text in tree.items():
            os.makedirs(os.path.join(root, os.path.dirname(rel)), exist_ok=True)
            with open(os.path.join(root, rel), "w") as fh:
                fh.write(text)
        errors = check(root)
    cycle = any(e.startswith("include cycle") and "io/b.cpp -> io/a.hpp" in e for e in errors)
    layer = any(e.startswith("model/x.hpp includes io/b.hpp") for e in errors)
    print(f"self-test: cycle {'found' if cycle else 'MISSED'}, layer {'found' if layer else 'MISSED'}")
    return 0 if cycle and layer else 1


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), ".."))
    errors = check(root)
    for e in errors:
        print(e)
    return 1 if errors else 0


def check(root):
    files = sorted(sources(root))
    errors = []
    graph = {}  # unit -> {unit: (file, included file)}
    for src in files:
        with open(os.path.join(root, src), encoding="utf-8") as fh:
            text = fh.read()
        top = src.split(os.sep)[0]
        for inc in INCLUDE.findall(text):
            dst = resolve(root, src, inc)
            if dst is None:
                continue  # a library header (toml++, Eigen, fccp beside it is found above)
            to = dst.split(os.sep)[0]
            if to not in LAYERS[top]:
                errors.append(f"{src} includes {dst}: {top}/ may include only {', '.join(sorted(LAYERS[top]))}")
            a, b = unit(src), unit(dst)
            if a != b:
                graph.setdefault(a, {}).setdefault(b, (src, dst))
    # Cycles among units: depth-first search, reporting each cycle once.
    state, stack, seen_cycles = {}, [], set()

    def visit(u):
        state[u] = 1
        stack.append(u)
        for v in sorted(graph.get(u, {})):
            if state.get(v) == 1:
                cyc = stack[stack.index(v):] + [v]
                key = frozenset(cyc)
                if key not in seen_cycles:
                    seen_cycles.add(key)
                    steps = [f"{graph[x][y][0]} -> {graph[x][y][1]}" for x, y in zip(cyc, cyc[1:])]
                    errors.append("include cycle: " + "; ".join(steps))
            elif v not in state:
                visit(v)
        stack.pop()
        state[u] = 2

    for u in sorted(graph):
        if u not in state:
            visit(u)
    print(f"check_includes: {len(files)} files, {sum(len(v) for v in graph.values())} unit dependencies, "
          f"{len(errors)} problem(s)")
    return errors


if __name__ == "__main__":
    sys.exit(main())
