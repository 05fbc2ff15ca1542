#!/usr/bin/python3
"""Runs every command block of README.md and of the documentation pages, in order, with small
budgets.

First it checks the README's opening: its first command block is exactly the main job
(MAIN_JOB: set-up, the default campaign, its plot) and its second exactly the test command
(TEST_COMMAND), nothing merged into them.

Then it runs the command blocks of the README, then those of every page of docs/ (the folder
beside the README), the pages in DOCS_ORDER: the order in which the README used to hold their
sections, so that later examples read what earlier ones wrote (the sensitivity and replay
examples read the first campaign's runs, the gait2 plot the transfer example's campaign). A page
of docs/ that DOCS_ORDER does not name runs after them, in the order of its name (and is named in
the output, so it can be placed); a page that DOCS_ORDER names but docs/ lacks fails the test.

A command block is a fenced block without a language whose lines start with `build/gaitopt`,
`scripts/NAME.sh|py` or `flock` (output blocks such as the ranked table are not commands). Each line is
a shell command (a `#` comment ends it; `a && b` chains run as one line), run by bash in one
scratch folder, in that order. Every command must exit 0.

Rewriting (only numbers and sizes; the commands, options, paths and order are the pages'):
  * compare, sweep, optimize, calibrate: --budget N -> SMALL_BUDGET (added when absent); --seeds N (added
    when absent) -> the highest seed that a README path DIR/runs/OPTIMIZER/SEED reads, so those
    runs exist;
  * sweep --range a:b:n -> a:b:2; sensitivity --points N -> 3, --trajectories N -> 2;
    transfer --instances N -> 3; landscape --points N -> 20, --seeds K -> 1;
  * on the gait: short simulations through --set sim.step_time=0.1 --set sim.settle_time=0.1
    (except a key the command sweeps; not for calibrate, which fits them);
  * `< genomes.txt`: the test writes genomes.txt, two lines of 65 numbers, as the comment says.
Skipped, with the reason printed:
  * scripts/setup.sh (installs Debian packages and builds: the test runs inside a build);
  * scripts/test.sh (runs this whole suite, this test included);
  * scripts/fuzz.sh and the `cmake --preset` sanitizer builds (minutes each; CI runs them);
  * the `flock ... python/bench/overhead.py` benchmark (a timing run, not a check; needs the
    benchmark programs and minutes);
  * ```python and ```cpp blocks: API sketches of the Python module (one uses an undefined X)
    and of the C++ library; the module is tested by python/tests, the library by the C++ suites
    and the installed-package consumer;
  * ```{directive} blocks of the pages (toctree, the API reference's doxygen directives): Sphinx
    builds them (scripts/docs.sh).
Usage: readme_commands_test.py README.md BUILD_DIR SCRATCH_DIR
"""
import os
import re
import shutil
import subprocess
import sys
import time

# The README's first two command blocks, line by line.
MAIN_JOB = ['scripts/setup.sh && build/gaitopt compare --out campaigns/main',
            'build/gaitopt plot campaigns/main']
TEST_COMMAND = ['scripts/test.sh']
SMALL_BUDGET = 30
FAST_GAIT = ['sim.step_time=0.1', 'sim.settle_time=0.1']
# The pages of docs/, in the order in which the README held their sections before they moved
# there (getting started: the README's opening and example campaign; analysis: sensitivity and
# sweeps; viewer: replay, viewer, videos and report), then the pages it never held.
DOCS_ORDER = ['getting-started.md', 'commands.md', 'objective.md', 'findings-optimizer-field.md',
              'findings-suite.md',
              'analysis.md', 'viewer.md', 'calibration.md', 'findings-calibration.md',
              'instances.md', 'findings-robust-gait.md', 'two-objectives.md', 'records.md',
              'optimizers.md', 'library.md',
              'findings-speed.md', 'findings-landscape.md', 'python.md', 'cluster.md',
              'hardening.md', 'api.md',
              'architecture.md', 'references.md', 'license.md', 'index.md']


def command_blocks(readme):
    blocks, current, language = [], None, None
    for number, line in enumerate(readme.split('\n'), 1):
        if line.startswith('```'):
            if current is None:
                current, language = [], line[3:].strip()
            else:
                blocks.append((language, current))
                current = None
            continue
        if current is not None:
            current.append((number, line))
    return blocks


def is_command(line):
    # Not the layout block's "scripts/      setup.sh, ..." (a folder, then prose).
    return re.match(r'(build/gaitopt|scripts/[\w.-]+\.(sh|py)|flock)(\s|$)', line) is not None


def join_continuations(lines):
    out, pending = [], None
    for number, line in lines:
        if pending is not None:
            pending = (pending[0], pending[1][:-1] + ' ' + line.strip())
        else:
            pending = (number, line)
        if not pending[1].endswith('\\'):
            out.append(pending)
            pending = None
    return out


def strip_comment(command):
    # A '#' preceded by whitespace starts a shell comment (none of the commands quote one).
    return re.split(r'\s#', command, maxsplit=1)[0].strip()


def rewrite_gaitopt(command, seeds):
    words = command.split()
    sub = words[1] if len(words) > 1 else ''
    text = command
    if sub in ('compare', 'sweep', 'optimize', 'calibrate'):
        if re.search(r'--budget \d+', text):
            text = re.sub(r'--budget \d+', '--budget %d' % SMALL_BUDGET, text)
        else:
            text += ' --budget %d' % SMALL_BUDGET
    if sub in ('compare', 'sweep'):
        if re.search(r'--seeds \d+', text):
            text = re.sub(r'--seeds \d+', '--seeds %d' % seeds, text)
        else:
            text += ' --seeds %d' % seeds
    if sub == 'sweep':
        text = re.sub(r'--range ([^:\s]+):([^:\s]+):\d+', r'--range \1:\2:2', text)
    if sub == 'sensitivity':
        text = re.sub(r'--points \d+', '--points 3', text)
        text = re.sub(r'--trajectories \d+', '--trajectories 2', text)
    if sub == 'transfer':
        text = re.sub(r'--instances \d+', '--instances 3', text)
    if sub == 'landscape':
        text = re.sub(r'--points \d+', '--points 20', text)
        text = re.sub(r'--seeds \d+', '--seeds 1', text)
    gait = '--objective' not in text or '--objective gait' in text
    if sub in ('evaluate', 'optimize', 'compare', 'sweep', 'sensitivity', 'replay',
               'landscape') and gait:
        swept = re.search(r'--param (\S+)', text)
        for setting in FAST_GAIT:
            if swept and setting.startswith(swept.group(1) + '='):
                continue
            # Before a trailing '< file' redirection.
            head, redirect, tail = text.partition(' <')
            text = head + ' --set ' + setting + redirect + tail
    return text


def rewrite(command, seeds):
    parts = [p.strip() for p in command.split('&&')]
    return ' && '.join(rewrite_gaitopt(p, seeds) if p.startswith('build/gaitopt') else p
                       for p in parts)


def opening_errors(readme):
    """What is wrong with the README's first two command blocks ([] when they are right)."""
    plain = [[line.rstrip() for _, line in lines if line.strip()]
             for language, lines in command_blocks(readme) if not language]
    errors = []
    for index, (what, expected) in enumerate((('main job', MAIN_JOB),
                                              ('test command', TEST_COMMAND))):
        got = plain[index] if index < len(plain) else []
        if got != expected:
            errors.append('command block %d (the %s) is %r: expected exactly %r'
                          % (index + 1, what, got, expected))
    return errors


def pages(readme_path):
    """[(name, text)]: the README, then the pages of docs/ in DOCS_ORDER, then the others."""
    with open(readme_path) as f:
        out = [('README.md', f.read())]
    docs = os.path.join(os.path.dirname(os.path.abspath(readme_path)), 'docs')
    present = sorted(n for n in os.listdir(docs) if n.endswith('.md')) if os.path.isdir(docs) \
        else []
    missing = [n for n in DOCS_ORDER if n not in present]
    if missing:
        raise SystemExit('docs/ lacks %s, named in DOCS_ORDER (%s)' % (', '.join(missing), docs))
    others = [n for n in present if n not in DOCS_ORDER]
    for name in others:
        print('note: docs/%s is not in DOCS_ORDER; its commands run after the others' % name)
    for name in DOCS_ORDER + others:
        with open(os.path.join(docs, name)) as f:
            out.append(('docs/' + name, f.read()))
    return out


def main():
    readme_path, build, scratch = sys.argv[1], sys.argv[2], sys.argv[3]
    with open(readme_path) as f:
        readme = f.read()
    errors = opening_errors(readme)
    for e in errors:
        print('README opening: ' + e)
    if errors:
        return 1
    texts = pages(readme_path)
    seeds = max([int(s) for _, text in texts for s in re.findall(r'/runs/[^/\s]+/(\d+)', text)]
                + [1])
    shutil.rmtree(scratch, ignore_errors=True)
    os.makedirs(scratch)
    os.symlink(os.path.abspath(build), os.path.join(scratch, 'build'))
    source = os.path.dirname(os.path.abspath(readme_path))
    for folder in ('data', 'scripts', 'python'):
        os.symlink(os.path.join(source, folder), os.path.join(scratch, folder))
    with open(os.path.join(scratch, 'genomes.txt'), 'w') as f:
        for value in ('0.5', '0.25'):
            f.write(' '.join([value] * 65) + '\n')

    failures, ran, skipped, directives = [], 0, 0, 0
    blocks = [(page, language, lines) for page, text in texts
              for language, lines in command_blocks(text)]
    for page, language, lines in blocks:
        first = lines[0][0] - 1 if lines else 0
        if language.startswith('{'):
            directives += 1  # a Sphinx directive (toctree, doxygen...): scripts/docs.sh builds it
            continue
        if language:
            print('skip ```%s block at %s line %d: an API sketch, tested by python/tests and the '
                  'C++ suites' % (language, page, first))
            skipped += 1
            continue
        commands = [(n, l) for n, l in join_continuations(lines) if is_command(l)]
        for number, line in commands:
            number = '%s line %d' % (page, number)
            command = strip_comment(line)
            parts = [p.strip() for p in command.split('&&')]
            kept = []
            for p in parts:
                if p.startswith('scripts/setup.sh'):
                    print('skip %s: scripts/setup.sh installs packages and builds' % number)
                elif p.startswith('scripts/test.sh'):
                    print('skip %s: scripts/test.sh runs this suite' % number)
                elif p.startswith('scripts/fuzz.sh'):
                    print('skip %s: scripts/fuzz.sh fuzzes for minutes (CI runs it)' % number)
                elif p.startswith('cmake --preset') or p.startswith('cmake --build --preset') \
                        or p.startswith('ctest --preset'):
                    print('skip %s: a sanitizer build (minutes; CI runs it)' % number)
                elif p.startswith('flock') and 'bench' in p:
                    print('skip %s: a benchmark (timing, minutes), not a check' % number)
                else:
                    kept.append(p)
            if not kept:
                skipped += 1
                continue
            run = rewrite(' && '.join(kept), seeds)
            start = time.time()
            result = subprocess.run(['bash', '-c', run], cwd=scratch, stdout=subprocess.PIPE,
                                    stderr=subprocess.PIPE, universal_newlines=True)
            print('%s (%.1f s, exit %d): %s' % (number, time.time() - start,
                                                result.returncode, run))
            ran += 1
            if result.returncode != 0:
                failures.append(number)
                print('  FAILED; stderr:\n' + result.stderr[-2000:])
    print('%d commands run from %d pages, %d skipped, %d failed (%d Sphinx directive blocks '
          'left to scripts/docs.sh)' % (ran, len(texts), skipped, len(failures), directives))
    for number in failures:
        print('  failed: ' + number)
    if ran == 0:
        print('no command found in README.md or docs/')
        return 1
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main())
