#!/usr/bin/python3
"""compare --export ioh read as IOHanalyzer reads it.

The reader below re-implements, step by step, IOHanalyzer's loading path of
IOHprofiler/IOHAnalyzer master 9be7c73 (DESCRIPTION Version 0.1.5.2; R/readFiles.R and
R/DataSet.R unchanged in branch Dev-1.6.0, 0.1.6.0), i.e. DataSetList(path) ->
check_format -> read_index_file -> DataSet:
  * read_index_file tries read_index_file__IOH; line 1 goes through
    read.csv(quote = c("\"", "'")): R's scan takes the first quote character only, so only
    double quotes quote (anywhere in a field, commas inside them kept, the quotes removed);
    each field is split at its first '=', both sides trimmed, single quotes deleted from the
    value; maximization gets as.logical(value before that deletion), other values
    as.numeric, each kept only when not NA. DataSet then needs isTRUE/isFALSE(maximization).
  * line 3: strsplit(',') + trimws; record[1] the data file, each further entry
    instance:evaluations|value (exactly two parts each, else R's matrix(nrow = 2) misreads);
    runs with evaluations <= 0 dropped.
  * check_format: a .dat whose first line starts with '"function' is TWO_COL when fread
    counts 2 fields on it, IOHprofiler otherwise (n_data_column = 5, target column 3).
  * read_dat: fread(sep = ' ', fill = TRUE, character); header rows are rows whose first
    field holds no digit; columns 1..(fewest non-empty fields of a header row); each block
    between headers is one run; as.numeric (None -> NA).
  * DataSet: maxRT = pmax(last row's evaluations, info maxRT); finalFV = last row's column 3
    (column 1 for TWO_COL); one block per instance entry.
Every run is exported, also one without a feasible value; IOHanalyzer's success rates and\nERT then agree with summary.csv.\nUsage: ioh_analyzer_reader_test.py GAITOPT_BINARY SCRATCH_DIR
"""
import json
import math
import os
import re
import shutil
import subprocess
import sys


class ReadError(Exception):
    pass


def r_scan_csv_fields(line, quote='"'):
    """R scan(sep = ',') field splitting with one quote character, quotes removed."""
    fields, cur, inquote, i = [], [], False, 0
    while i < len(line):
        c = line[i]
        if c == quote:
            if inquote and i + 1 < len(line) and line[i + 1] == quote:
                cur.append(quote)  # doubled quote inside a quoted part
                i += 2
                continue
            inquote = not inquote
        elif c == ',' and not inquote:
            fields.append(''.join(cur))
            cur = []
        else:
            cur.append(c)
        i += 1
    fields.append(''.join(cur))
    return fields


def r_as_logical(text):
    return {'T': True, 'TRUE': True, 'true': True, 'True': True,
            'F': False, 'FALSE': False, 'false': False, 'False': False}.get(text)


def r_as_numeric(text):
    t = text.strip()
    try:
        return float(t)
    except ValueError:
        return None  # NA


def read_index_file_ioh(fname):
    with open(fname) as f:
        lines = f.read().split('\n')
    blocks = []
    for at in range(0, len(lines), 3):
        chunk = lines[at:at + 3]
        if not chunk or chunk == [''] or all(x == '' for x in chunk):
            break
        if len(chunk) < 3:
            raise ReadError('incomplete .info block')
        header = {}
        for field in r_scan_csv_fields(chunk[0]):
            field = field.strip()
            if '=' not in field:
                raise ReadError('field without "=": %r' % field)
            name, value = field.split('=', 1)
            name, value = name.strip(), value.strip()
            header[name] = value.replace("'", '')
            converted = r_as_logical(value) if name == 'maximization' else r_as_numeric(value)
            if converted is not None:
                header[name] = converted
        record = [x.strip() for x in chunk[2].split(',')]
        if len(record) < 2 or record[1] == '':
            raise ReadError('%s is incomplete' % fname)
        instances, maxrts, finals = [], [], []
        for entry in record[1:]:
            parts = entry.split(':')
            if len(parts) != 2:
                raise ReadError('run entry %r is not instance:evaluations|value' % entry)
            rt_fv = parts[1].split('|')
            if len(rt_fv) != 2:
                raise ReadError('run entry %r is not instance:evaluations|value' % entry)
            rt = r_as_numeric(rt_fv[0])
            if rt is None or rt <= 0:
                continue
            instances.append(r_as_numeric(parts[0]))
            maxrts.append(rt)
            finals.append(r_as_numeric(rt_fv[1]))
        datafile = os.path.join(os.path.dirname(fname), record[0].replace('\\', '/'))
        blocks.append(dict(header, comment=chunk[1], datafile=datafile, instance=instances,
                           maxRT=maxrts, finalFV=finals))
    return blocks


def fread_fields(line):
    """data.table fread(sep = ' ') of one line: fields, a field starting with '"' quoted."""
    fields, i = [], 0
    while i <= len(line):
        if i < len(line) and line[i] == '"':
            j = line.index('"', i + 1)
            fields.append(line[i + 1:j])
            i = j + 2
        else:
            j = line.find(' ', i)
            if j < 0:
                j = len(line)
            fields.append(line[i:j])
            i = j + 1
    return fields


def check_format(datafile):
    with open(datafile) as f:
        first = f.readline().rstrip('\n')
    if first.startswith('% function') or first.startswith('% f evaluations'):
        return 'COCO'
    if first.startswith('"function'):
        return 'TWO_COL' if len(fread_fields(first)) == 2 else 'IOHprofiler'
    raise ReadError('unknown data format in ' + datafile)


def read_dat(datafile):
    with open(datafile) as f:
        rows = [fread_fields(l.rstrip('\n')) for l in f if l.strip()]
    width = max(len(r) for r in rows)
    rows = [r + [''] * (width - len(r)) for r in rows]
    idx = [i for i, r in enumerate(rows) if not re.search(r'\d+', r[0])]
    if not idx or idx[0] != 0:
        raise ReadError('no header row first in ' + datafile)
    header_len = min(sum(1 for x in rows[i] if x != '') for i in idx)
    idx.append(len(rows))
    runs = []
    for a, b in zip(idx, idx[1:]):
        block = [[r_as_numeric(x) for x in r[:header_len]] for r in rows[a + 1:b]]
        if not block:
            raise ReadError('empty run block in ' + datafile)
        runs.append(block)
    return runs


def data_set(info):
    """DataSet(info) for one .info block: what IOHanalyzer would hold, or ReadError."""
    maximization = info.get('maximization')
    if maximization is not True and maximization is not False:
        raise ReadError('unclear whether we should maximize or minimize: %r' % (maximization,))
    fmt = check_format(info['datafile'])
    runs = read_dat(info['datafile'])
    target = 3 if fmt == 'IOHprofiler' else 2
    if fmt == 'IOHprofiler' and len(runs[0][0]) < 5:
        raise ReadError('IOHprofiler format needs 5 data columns')
    for run in runs:
        for row in run:
            if row[0] is None or row[target - 1] is None:
                raise ReadError('non-numeric evaluations or target value')
    max_rt = [max(run[-1][0], m) for run, m in zip(runs, info['maxRT'])]
    final_fv = [run[-1][target - 1 if fmt == 'IOHprofiler' else 0] for run in runs]
    if len(info['instance']) != len(runs):
        raise ReadError('the number of instances in the info differs from the data')
    return dict(format=fmt, maximization=maximization, runs=runs, maxRT=max_rt,
                finalFV=final_fv, algId=info['algId'], algInfo=info['algInfo'],
                DIM=info['DIM'], funcId=info['funcId'])


failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print('FAIL: ' + what)


def reader_rejects_the_old_export(scratch):
    # gaitopt 0.1.0's export: single quotes, a comma in algInfo, two columns.
    d = os.path.join(scratch, 'old')
    os.makedirs(os.path.join(d, 'data_f1_sphere'))
    with open(os.path.join(d, 'IOHprofiler_f1_sphere.info'), 'w') as f:
        f.write("suite = 'gaitopt', funcId = 1, funcName = 'sphere', DIM = 3, maximization = 'F',"
                " algId = 'random', algInfo = 'gaitopt 0.1.0, best feasible value'\n%\n"
                "data_f1_sphere/IOHprofiler_f1_DIM3.dat, 1:10|1.0e-01\n")
    with open(os.path.join(d, 'data_f1_sphere', 'IOHprofiler_f1_DIM3.dat'), 'w') as f:
        f.write('"function evaluation" "best-so-far f(x)"\n1 +2.0e-01\n10 +1.0e-01\n')
    try:
        data_set(read_index_file_ioh(os.path.join(d, 'IOHprofiler_f1_sphere.info'))[0])
        check(False, 'the reader accepted the old export')
    except (ReadError, ValueError) as e:
        print('old export refused as expected: %s' % e)


def summary_rows(path):
    """summary.csv per optimizer: {target: (success rate, ERT, inf when no run succeeded)}."""
    with open(path) as f:
        lines = f.read().splitlines()
    header = lines[0].split(',')
    rows = {}
    for line in lines[1:]:
        cells = dict(zip(header, line.split(',')))
        targets = {}
        for key in header:
            if key.startswith('success_'):
                t = key[len('success_'):]
                ert = cells['ert_' + t]
                targets[float(t)] = (float(cells[key]), float(ert) if ert else math.inf)
        rows[cells['optimizer']] = targets
    return rows


def main():
    binary, scratch = sys.argv[1], sys.argv[2]
    shutil.rmtree(scratch, ignore_errors=True)
    os.makedirs(scratch)
    reader_rejects_the_old_export(scratch)
    gait = ['--budget', '12', '--set', 'sim.step_time=0.1', '--set', 'sim.settle_time=0.1']
    # The last campaign's gaits are all infeasible (no body stays above 0.99 m): exported all the same.
    for label, objective, sense, budget, extra in (
            ('sphere', 'sphere', False, 30, ['--objective', 'sphere', '--dim', '3', '--budget', '30']),
            ('gait', 'gait', True, 12, gait),
            ('infeasible', 'gait', True, 12, gait + ['--set', 'objective.min_height=0.99']),
            # Here (today's model) random has one feasible run and one without.
            ('mixed', 'gait', True, 12,
             gait + ['--set', 'objective.min_height=0.19', '--targets', '0.1,0.13'])):
        out = os.path.join(scratch, label)
        args = [binary, 'compare', '--optimizers', 'random,cmaes', '--seeds', '2', '--quiet',
                '--export', 'ioh', '--out', out] + extra
        run = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             universal_newlines=True)
        check(run.returncode == 0, '%s campaign failed: %s' % (label, run.stderr))
        summary = summary_rows(os.path.join(out, 'summary.csv'))
        for alg in ('random', 'cmaes'):
            # Every run, by best.json; one without a feasible value ends at the worst value.
            finals = []
            for seed in (1, 2):
                with open(os.path.join(out, 'runs', alg, str(seed), 'best.json')) as f:
                    best = json.load(f)
                worst = -math.inf if sense else math.inf
                finals.append(best['best_feasible']['value'] if 'best_feasible' in best else worst)
            if label == 'sphere':
                check(all(math.isfinite(v) for v in finals), 'sphere runs are feasible')
            if label == 'infeasible':
                check(all(math.isinf(v) for v in finals), 'infeasible runs found no feasible value')
            info_path = os.path.join(out, 'ioh', alg, 'IOHprofiler_f1_%s.info' % objective)
            if not os.path.exists(info_path):
                check(False, 'missing ' + info_path)
                continue
            try:
                blocks = read_index_file_ioh(info_path)
                ds = data_set(blocks[0])
            except (ReadError, ValueError) as e:
                check(False, '%s: IOHanalyzer would not load it: %s' % (info_path, e))
                continue
            print('%s %s: %d runs, format %s, maximization %r, finalFV %r' %
                  (objective, alg, len(ds['runs']), ds['format'], ds['maximization'],
                   ds['finalFV']))
            check(len(blocks) == 1, 'one block per .info')
            check(ds['format'] == 'IOHprofiler', 'format %s' % ds['format'])
            check(ds['maximization'] is sense, 'maximization %r' % ds['maximization'])
            check(ds['algId'] == alg, 'algId %r' % ds['algId'])
            check(ds['algInfo'].endswith(', best feasible value'), 'algInfo %r' % ds['algInfo'])
            check(ds['funcId'] == 1, 'funcId %r' % ds['funcId'])
            check(ds['DIM'] == (3 if objective == 'sphere' else 65), 'DIM %r' % ds['DIM'])
            check(blocks[0]['maxRT'] == [float(budget)] * len(finals),
                  'maxRT %r' % blocks[0]['maxRT'])
            check(len(ds['runs']) == len(finals), 'runs %d' % len(ds['runs']))
            for r, run_rows in enumerate(ds['runs']):
                evals = [row[0] for row in run_rows]
                best = [row[2] for row in run_rows]
                check(evals == sorted(set(evals)), 'evaluations increase')
                monotone = all((b >= a) if sense else (b <= a) for a, b in zip(best, best[1:]))
                check(monotone, 'best-so-far is monotone in the sense')
                check(ds['maxRT'][r] == budget, 'maxRT of .dat = budget')
                check(math.isclose(ds['finalFV'][r], blocks[0]['finalFV'][r], rel_tol=1e-9),
                      'finalFV of .dat %r = .info %r' % (ds['finalFV'][r],
                                                          blocks[0]['finalFV'][r]))
                check(math.isclose(ds['finalFV'][r], finals[r], rel_tol=1e-9),
                      'finalFV %r = best.json %r' % (ds['finalFV'][r], finals[r]))
            # IOHanalyzer's fixed-target view agrees with summary.csv: success rate and ERT.
            for target, (success, ert) in summary[alg].items():
                hits = []
                for r, run_rows in enumerate(ds['runs']):
                    reached = [row[0] for row in run_rows
                               if (row[2] >= target if sense else row[2] <= target)]
                    hits.append(reached[0] if reached else None)
                n_hit = sum(h is not None for h in hits)
                spent = sum(h if h is not None else ds['maxRT'][r] for r, h in enumerate(hits))
                check(math.isclose(n_hit / len(hits), success),
                      '%s %s target %g: IOH success %d/%d, summary.csv %g' %
                      (label, alg, target, n_hit, len(hits), success))
                ioh_ert = spent / n_hit if n_hit else math.inf
                check(math.isclose(ioh_ert, ert), '%s %s target %g: IOH ERT %g, summary.csv %g' %
                      (label, alg, target, ioh_ert, ert))
    if failures:
        print('%d failures' % len(failures))
        return 1
    print('IOHanalyzer reader: every export loads')
    return 0


if __name__ == '__main__':
    sys.exit(main())
