#!/usr/bin/python3
"""Checks the house's layering from the sources alone (docs/architecture.md):

  1. no include cycle between the project's own units (a .hpp and its .cpp are one unit);
  2. no arrow upwards: a layer includes only the layers below it (ALLOWED);
  3. no source file over MAX_LINES lines, except the tables of data in TABLES.

Prints every violation and exits 1 when there is one. Usage: check_layers.py SOURCE_DIR
"""
import os
import re
import sys

# What each layer (a top-level folder; its subfolders are part of it) may include.
ALLOWED = {
    "sim": set(),
    "objective": {"sim"},
    "optimizers": {"objective", "sim"},
    "results": {"optimizers", "objective"},
    "experiments": {"results", "optimizers", "objective", "sim"},
    "mpi": {"objective", "sim"},
    "app": {"experiments", "results", "mpi", "optimizers", "objective", "sim"},
    "python": {"experiments", "results", "optimizers", "objective", "sim"},
}
MAX_LINES = 450
# Tables of data (one row per algorithm), exempt from the length rule.
TABLES = {"optimizers/pagmo/table.cpp"}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def sources(root):
    for layer in ALLOWED:
        for folder, _, files in os.walk(os.path.join(root, layer)):
            for name in sorted(files):
                if name.endswith((".cpp", ".hpp")):
                    yield os.path.relpath(os.path.join(folder, name), root)


def unit_of(path):
    return os.path.splitext(path)[0]


def layer_of(path):
    return path.split("/", 1)[0]


def cycles(graph):
    """The strongly connected components with more than one unit (Tarjan), iteratively."""
    index, low, on_stack, stack, found = {}, {}, set(), [], []
    counter = 0
    for start in sorted(graph):
        if start in index:
            continue
        work = [(start, iter(sorted(graph[start])))]
        index[start] = low[start] = counter
        counter += 1
        stack.append(start)
        on_stack.add(start)
        while work:
            node, children = work[-1]
            advanced = False
            for child in children:
                if child not in graph:
                    continue
                if child not in index:
                    index[child] = low[child] = counter
                    counter += 1
                    stack.append(child)
                    on_stack.add(child)
                    work.append((child, iter(sorted(graph[child]))))
                    advanced = True
                    break
                if child in on_stack:
                    low[node] = min(low[node], index[child])
            if advanced:
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                component = []
                while True:
                    member = stack.pop()
                    on_stack.discard(member)
                    component.append(member)
                    if member == node:
                        break
                if len(component) > 1:
                    found.append(sorted(component))
    return found


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else "."
    graph, problems = {}, []
    for path in sources(root):
        unit = unit_of(path)
        graph.setdefault(unit, set())
        with open(os.path.join(root, path), encoding="utf-8") as f:
            lines = f.readlines()
        if len(lines) > MAX_LINES and path not in TABLES:
            problems.append(f"{path}: {len(lines)} lines (at most {MAX_LINES})")
        for number, line in enumerate(lines, 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            target = m.group(1)
            if layer_of(target) not in ALLOWED:
                continue  # a system or third-party header
            if unit_of(target) != unit:
                graph[unit].add(unit_of(target))
            source_layer, target_layer = layer_of(path), layer_of(target)
            if target_layer != source_layer and target_layer not in ALLOWED[source_layer]:
                problems.append(f"{path}:{number}: {source_layer}/ includes {target} "
                                f"({target_layer}/ is not below {source_layer}/)")
    for component in cycles(graph):
        problems.append("include cycle: " + " -> ".join(component))
    for p in problems:
        print(p)
    print(f"check_layers: {len(graph)} units, {sum(len(v) for v in graph.values())} include "
          f"arrows, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
