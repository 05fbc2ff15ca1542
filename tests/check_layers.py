#!/usr/bin/python3
"""Checks the house's layering from the sources alone (docs/architecture.md):

  1. no include cycle between the project's own units (a .hpp and its .cpp are one unit);
  2. no arrow upwards: a layer includes only the layers below it (ALLOWED), whether the include
     is written "layer/x.hpp", <layer/x.hpp> or relative to the including file ("x.hpp",
     "../layer/x.hpp"; a relative include of the project's own header is itself a problem: the
     project writes them from the root);
  3. no CMake target of a layer links a project library of a layer that is not below it
     (target_link_libraries in each layer's CMakeLists.txt, by the same table);
  4. no unit (a .hpp with its .cpp) over MAX_UNIT_LINES lines, except the tables of data in
     TABLES.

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
MAX_UNIT_LINES = 600
# Tables of data (one row per algorithm), exempt from the length rule (as units).
TABLES = {"optimizers/pagmo/table"}
INCLUDE = re.compile(r'^\s*#\s*include\s+([<"])([^">]+)[">]')
LIBRARY = re.compile(r"add_library\(\s*(gaitopt_\w+)")
LINKS = re.compile(r"target_link_libraries\(\s*(gaitopt_\w+)([^)]*)\)", re.S)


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


def resolve(root, path, quote, target):
    """The root-relative path of an included project header, or None for another header; and
    whether it was written relative to the including file."""
    if layer_of(target) in ALLOWED and os.path.exists(os.path.join(root, target)):
        return target, False
    if quote == '"':
        near = os.path.normpath(os.path.join(os.path.dirname(path), target))
        if layer_of(near) in ALLOWED and os.path.exists(os.path.join(root, near)):
            return near, True
    if layer_of(target) in ALLOWED and quote == '"':
        return target, False  # a header that is not there (the compiler says so)
    return None, False


def cmake_links(root):
    """(layer, CMakeLists path, target, linked target) of each project library link."""
    layer_of_target, links = {}, []
    for layer in ALLOWED:
        for folder, _, files in os.walk(os.path.join(root, layer)):
            if "CMakeLists.txt" not in files:
                continue
            path = os.path.join(folder, "CMakeLists.txt")
            text = open(path, encoding="utf-8").read()
            for m in LIBRARY.finditer(text):
                layer_of_target[m.group(1)] = layer
            for m in LINKS.finditer(text):
                for linked in re.findall(r"gaitopt::(\w+)|\b(gaitopt_\w+)", m.group(2)):
                    name = linked[1] or "gaitopt_" + linked[0]
                    links.append((layer, os.path.relpath(path, root), m.group(1), name))
    return [(layer, path, target, linked, layer_of_target.get(linked))
            for layer, path, target, linked in links]


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else "."
    graph, problems, sizes = {}, [], {}
    for path in sources(root):
        unit = unit_of(path)
        graph.setdefault(unit, set())
        with open(os.path.join(root, path), encoding="utf-8") as f:
            lines = f.readlines()
        sizes[unit] = sizes.get(unit, 0) + len(lines)
        for number, line in enumerate(lines, 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            target, relative = resolve(root, path, m.group(1), m.group(2))
            if target is None:
                continue  # a system or third-party header
            if relative:
                problems.append(f"{path}:{number}: includes {m.group(2)} relative to itself "
                                f"(write \"{target}\")")
            if unit_of(target) != unit:
                graph[unit].add(unit_of(target))
            source_layer, target_layer = layer_of(path), layer_of(target)
            if target_layer != source_layer and target_layer not in ALLOWED[source_layer]:
                problems.append(f"{path}:{number}: {source_layer}/ includes {target} "
                                f"({target_layer}/ is not below {source_layer}/)")
    for unit, size in sorted(sizes.items()):
        if size > MAX_UNIT_LINES and unit not in TABLES:
            problems.append(f"{unit}: {size} lines in its .hpp and .cpp (at most {MAX_UNIT_LINES})")
    links = cmake_links(root)
    for layer, path, target, linked, linked_layer in links:
        if linked_layer and linked_layer != layer and linked_layer not in ALLOWED[layer]:
            problems.append(f"{path}: {target} links {linked} ({linked_layer}/ is not below "
                            f"{layer}/)")
    for component in cycles(graph):
        problems.append("include cycle: " + " -> ".join(component))
    for p in problems:
        print(p)
    print(f"check_layers: {len(graph)} units, {sum(len(v) for v in graph.values())} include "
          f"arrows, {len(links)} library links, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
