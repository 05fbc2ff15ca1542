#!/usr/bin/python3
"""One table of the robust-gait recipe study (docs/recipe.md): every transferred campaign under
the folders given, one row per (campaign, optimizer).

    /usr/bin/python3 examples/recipe_table.py campaigns/recipe [--csv FILE] [--markdown]

A campaign is a folder with manifest.json and transfer.csv (`gaitopt transfer DIR`); a sweep's
campaigns are its subfolders. For each optimizer the row gives the training configuration (K
training robots, fold, distance floor, evaluations and walks per run, from the manifest), the
cost (walks and the runs' summed evaluation time), and the best gaits on the held-out robots:

- `heldout`: median over runs of each run's median held-out fitness (transfer_runs.csv);
- `upright`: share of the held-out walks that keep the body above the height limit and do not
  fail (the height rule alone, as for the manual gait's 84 %: `violation_m` 0 and no failure);
- `feasible`: share that are feasible under the campaign's own constraints (height and floor);
- `dist_cm`, `sway_cm`: median over runs of each run's median held-out distance and sway
  (transfer_summary.csv), and `pooled_dist_cm`, `pooled_sway_cm` over all held-out walks;
- `moonshot`: upright >= 90 %, pooled distance >= 13 cm and pooled sway <= the manual gait's on
  the same robots (transfer_references.csv).
"""
import argparse
import csv
import json
import os
import statistics
import sys


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def campaigns(roots):
    for root in roots:
        for folder, dirs, files in os.walk(root):
            dirs.sort()
            if "manifest.json" in files and "transfer.csv" in files:
                yield folder
                dirs[:] = []


def fnum(text):
    return float(text) if text not in ("", None) else float("nan")


def walk_stats(rows):
    """Shares and pooled medians of a list of transfer.csv rows (a failed walk: no distance and
    infinite sway, as transfer_summary.csv counts it)."""
    upright = sum(1 for r in rows if not r["failure"] and fnum(r["violation_m"]) <= 0.0)
    feasible = sum(1 for r in rows if r["feasible"] in ("1", "true"))
    dist = [0.0 if r["failure"] else fnum(r["distance_m"]) for r in rows]
    sway = [float("inf") if r["failure"] else fnum(r["sway_m"]) for r in rows]
    n = max(len(rows), 1)
    return {
        "walks": len(rows),
        "upright": upright / n,
        "feasible": feasible / n,
        "pooled_dist_cm": 100 * statistics.median(dist) if dist else float("nan"),
        "pooled_sway_cm": 100 * statistics.median(sway) if sway else float("nan"),
    }


def rows_of(folder):
    manifest = json.load(open(os.path.join(folder, "manifest.json")))
    config = manifest["config"]
    settings = config.get("objective_settings", {})
    robust = settings.get("objective.robust", "off")
    k = int(settings.get("objective.instances", "1")) if robust != "off" else 1
    budget = int(config["budget"])
    summary = {r["optimizer"]: r for r in read_csv(os.path.join(folder, "transfer_summary.csv"))}
    transfer = read_csv(os.path.join(folder, "transfer.csv"))
    references = read_csv(os.path.join(folder, "transfer_references.csv"))
    heldout = lambda rows: [r for r in rows if int(r["robot"]) >= 1000000001]
    manual = walk_stats(heldout([r for r in references if r["optimizer"] == "manual"]))
    times = {}
    for name in sorted(os.listdir(os.path.join(folder, "runs"))):
        for seed in os.listdir(os.path.join(folder, "runs", name)):
            path = os.path.join(folder, "runs", name, seed, "run.json")
            if os.path.exists(path):
                run = json.load(open(path))
                t = times.setdefault(name, [0, 0.0, 0])
                t[0] += 1
                t[1] += run.get("evaluation_time_s", 0.0)
                t[2] += run.get("simulations", 0)
    out = []
    for name, s in summary.items():
        if s.get("reference", "0") == "1":
            continue
        walks = walk_stats(heldout([r for r in transfer if r["optimizer"] == name]))
        runs, seconds, simulations = times.get(name, [0, 0.0, 0])
        moon = (walks["upright"] >= 0.9 and walks["pooled_dist_cm"] >= 13.0
                and walks["pooled_sway_cm"] <= manual["pooled_sway_cm"])
        out.append({
            "campaign": os.path.relpath(folder),
            "optimizer": name,
            "K": k,
            "fold": robust,
            "floor_cm": 100 * float(settings.get("objective.min_distance", "0")),
            "evaluations": budget,
            "walks_per_run": budget * k,
            "runs": runs,
            "walks_total": simulations,
            "eval_seconds": seconds,
            "nominal": fnum(s["nominal_median"]),
            "heldout": fnum(s["heldout_median"]),
            "upright": walks["upright"],
            "feasible": walks["feasible"],
            "dist_cm": 100 * fnum(s["heldout_distance_median_m"]),
            "sway_cm": 100 * fnum(s["heldout_sway_median_m"]),
            "pooled_dist_cm": walks["pooled_dist_cm"],
            "pooled_sway_cm": walks["pooled_sway_cm"],
            "manual_upright": manual["upright"],
            "manual_dist_cm": manual["pooled_dist_cm"],
            "manual_sway_cm": manual["pooled_sway_cm"],
            "moonshot": int(moon),
        })
    return out


COLUMNS = ["campaign", "optimizer", "K", "fold", "floor_cm", "evaluations", "walks_per_run",
           "runs", "heldout", "upright", "feasible", "dist_cm", "sway_cm", "pooled_dist_cm",
           "pooled_sway_cm", "moonshot"]


def cell(row, c):
    v = row[c]
    if c in ("upright", "feasible"):
        return f"{100 * v:.0f}%"
    if isinstance(v, float):
        return f"{v:.3g}" if c in ("nominal", "heldout") else f"{v:.1f}"
    return str(v)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("roots", nargs="+", help="study folders (searched for campaigns)")
    parser.add_argument("--csv", help="also write every column to this CSV")
    parser.add_argument("--markdown", action="store_true", help="print a Markdown table")
    args = parser.parse_args()
    rows = [r for folder in campaigns(args.roots) for r in rows_of(folder)]
    if not rows:
        sys.exit(f"recipe_table: no transferred campaign under {', '.join(args.roots)} "
                 "(expected folders with manifest.json and transfer.csv)")
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
            w.writeheader()
            w.writerows(rows)
    cells = [[cell(r, c) for c in COLUMNS] for r in rows]
    if args.markdown:
        print("| " + " | ".join(COLUMNS) + " |")
        print("|" + "---|" * len(COLUMNS))
        for line in cells:
            print("| " + " | ".join(line) + " |")
    else:
        widths = [max(len(c), *(len(line[i]) for line in cells)) for i, c in enumerate(COLUMNS)]
        print("  ".join(c.ljust(w) for c, w in zip(COLUMNS, widths)))
        for line in cells:
            print("  ".join(v.ljust(w) for v, w in zip(line, widths)))
    m = rows[0]
    print(f"manual gait on the same held-out robots: upright {100 * m['manual_upright']:.0f}%, "
          f"distance {m['manual_dist_cm']:.1f} cm, sway {m['manual_sway_cm']:.1f} cm")


if __name__ == "__main__":
    main()
