#!/usr/bin/python3
"""Doxygen INPUT_FILTER (docs/Doxyfile, set by scripts/docs.sh): reads a header's `//` comments
as documentation, so the API reference shows what the headers already say.

gaitopt's headers comment each public declaration with `//` lines above it; Doxygen reads only
`///` (or `/** */`). This filter prints the header with
  * the opening comment block (the `//` lines before the first other line) as the file's
    documentation (its first line ends with `\\file`);
  * every other line that starts, after indentation, with `//` (not `///` or `//!`) as `///`,
    with Doxygen's command characters in that text escaped outside `code spans` (`\\`, `@`,
    `<`, `>`, `&`, `#`, `%`, `$`), so std::vector<double> or QUANTITY@dt/4 read as written;
  * trailing `// ...` after code left alone (it stays a plain comment);
  * a using-declaration that brings a base's members into a class (`using Base::Name;`) as an
    empty line: Doxygen lists the base's overloads again in the derived class, which Sphinx
    reports as duplicate declarations; the reference documents them in the base.
Line numbers are unchanged. A header that already uses `///` is passed through as it is.
Usage: doxygen_filter.py HEADER (prints the filtered text on stdout).
"""
import re
import sys

COMMENT = re.compile(r'^(\s*)//(?![/!])(.*)$')
USING_DECLARATION = re.compile(r'^\s*using\s+[\w:]+::\w+\s*;\s*$')


def escape(text):
    # Outside `code spans` only: Doxygen shows a code span's text as it is.
    parts = text.split('`')
    for i in range(0, len(parts), 2):
        parts[i] = re.sub(r'([\\@<>&#%$])', r'\\\1', parts[i])
    return '`'.join(parts)


def filtered(lines):
    out, opening = [], True
    for line in lines:
        match = COMMENT.match(line)
        if opening and match and not match.group(1):
            # `\file` ends the first line: on its own line it would shift the line numbers,
            # before the text it would take the first word for the file's name.
            out.append('///' + escape(match.group(2)) + (' \\file' if not out else ''))
            continue
        opening = False
        if USING_DECLARATION.match(line):
            out.append('')
        elif match:
            out.append(match.group(1) + '///' + escape(match.group(2)))
        else:
            out.append(line)
    return out


def main():
    with open(sys.argv[1], encoding='utf-8') as f:
        text = f.read()
    lines = text.split('\n')
    sys.stdout.write('\n'.join(filtered(lines)))


if __name__ == '__main__':
    main()
