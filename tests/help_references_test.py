#!/usr/bin/python3
"""Every page the help texts, `gaitopt list`, the Python docstrings and the stub point at is one
the install has.

Reads the text a user of the installed program sees: `gaitopt --help` and every command's
--help (the build's commands.txt, which the man pages are made from), `gaitopt list`, the
docstrings of the Python module (every object it exports and their members) and gaitopt.pyi.
Refused in them: a README section, a Markdown page (NAME.md), a folder of the source tree
(docs/, scripts/, tests/, app/, ...) or a source file (NAME.cpp, NAME.hpp, NAME.sh). Checked:
every HTML page named (NAME.html) is a page of the built site (BUILD/docs/html, what gaitopt-doc
installs) and every man page named (gaitopt-NAME) is one of the build's (BUILD/man/man1).

Usage: help_references_test.py GAITOPT BUILD_DIR
"""
import importlib
import inspect
import os
import re
import subprocess
import sys

REFUSED = [
    (re.compile(r"\bREADME\b"), "a README section"),
    (re.compile(r"\b[\w-]+\.md\b"), "a Markdown page of the source tree"),
    (re.compile(r"(?<![\w/.])(docs|scripts|tests|app|examples/consumer|python|cmake)/[\w./-]+"),
     "a folder of the source tree"),
    (re.compile(r"\b[\w/-]+\.(cpp|hpp|sh)\b"), "a source file"),
]
# Pages by name (lower case: FILE.html is a placeholder), man pages by command (gaitopt-doc is the
# documentation's package, python3-gaitopt and libgaitopt-dev the others).
HTML = re.compile(r"\b([a-z][\w-]*)\.html\b")
MAN = re.compile(r"(?<![\w-])gaitopt-(?!doc\b)([a-z]+)\b")


def texts(gaitopt, build):
    with open(os.path.join(build, "commands.txt")) as f:
        yield "the help texts (commands.txt)", f.read()
    listed = subprocess.run([gaitopt, "list"], capture_output=True, text=True, check=True)
    yield "gaitopt list", listed.stdout
    sys.path.insert(0, os.path.join(build, "python"))
    module = importlib.import_module("gaitopt")
    docs = []
    for name, value in vars(module).items():
        if name.startswith("__"):
            continue
        docs.append((name, inspect.getdoc(value) or ""))
        if inspect.isclass(value):
            for member, inner in vars(value).items():
                if not member.startswith("__"):
                    docs.append(("%s.%s" % (name, member), inspect.getdoc(inner) or ""))
    for name, doc in docs:
        yield "the docstring of gaitopt.%s" % name, doc
    here = os.path.dirname(os.path.abspath(__file__))
    with open(os.path.join(here, "..", "python", "gaitopt.pyi")) as f:
        yield "gaitopt.pyi", f.read()


def main():
    gaitopt, build = sys.argv[1], sys.argv[2]
    site = os.path.join(build, "docs", "html")
    pages = {f[:-5] for f in os.listdir(site) if f.endswith(".html")} if os.path.isdir(site) else None
    man = {f[:-2] for f in os.listdir(os.path.join(build, "man", "man1")) if f.endswith(".1")}
    problems = []
    checked_html = checked_man = 0
    for where, text in texts(gaitopt, build):
        for pattern, what in REFUSED:
            for m in pattern.finditer(text):
                problems.append("%s names %s: %r" % (where, what, m.group(0)))
        for m in HTML.finditer(text):
            checked_html += 1
            if pages is not None and m.group(1) not in pages:
                problems.append("%s names %s.html, which the HTML site lacks" % (where, m.group(1)))
        for m in MAN.finditer(text):
            checked_man += 1
            if "gaitopt-" + m.group(1) not in man:
                problems.append("%s names gaitopt-%s, which has no man page" % (where, m.group(1)))
    for p in problems:
        print("FAIL:", p)
    if pages is None:
        print("note: %s missing: the HTML pages named were not checked (scripts/docs.sh builds it)" % site)
    print("help references: %d HTML pages and %d man pages named, %d problems" %
          (checked_html, checked_man, len(problems)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
