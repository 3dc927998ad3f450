#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""The paper's conditions decomposed (docs/evaluation-results.md, "The 2 x 2"): the same episodes
run in the four cells {79 deg depth camera, 360 deg lidar} x {realistic detector, perfect
semantics}, read from one `ssrzson eval` folder per cell. For each planner: SR and SPL per cell,
and what the lidar, perfect semantics and both are worth (paired SPL differences over the same
episodes, 95 % house-bootstrap intervals); then `ssr` against every other planner in each cell.

Each cell is NAME=DIR[,DIR...], NAME one of camera-realistic, camera-perfect, lidar-realistic,
lidar-perfect; the planners of every folder of a cell (episodes.jsonl or episodes.jsonl.gz) are
merged. --alias DIR:OLD=NEW renames a planner of one folder (a planner that ran under an older
name).

  /usr/bin/python3 scripts/two-by-two.py camera-realistic=val-habitat camera-perfect=x-camera-perfect \\
      lidar-realistic=x-lidar-realistic lidar-perfect=x-lidar-perfect --alias val-habitat:tare=ssr_geometric
"""
import argparse
import collections
import gzip
import importlib.util
import json
import os
import random
import sys

CELLS = ["camera-realistic", "camera-perfect", "lidar-realistic", "lidar-perfect"]
EFFECTS = [("lidar", "lidar-realistic", "camera-realistic"),
           ("perfect semantics", "camera-perfect", "camera-realistic"),
           ("both", "lidar-perfect", "camera-realistic")]

_spec = importlib.util.spec_from_file_location(
    "house_bootstrap", os.path.join(os.path.dirname(os.path.abspath(__file__)), "house-bootstrap.py"))
hb = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(hb)


def read_folder(folder, aliases):
    """planner -> episode id -> (success, spl), from every episodes.jsonl[.gz] in `folder`."""
    out = collections.defaultdict(dict)
    names = [n for n in ("episodes.jsonl", "episodes.jsonl.gz") if os.path.isfile(os.path.join(folder, n))]
    if not names:
        hb.fail(f"{folder}: no episodes.jsonl or episodes.jsonl.gz")
    for name in names:
        path = os.path.join(folder, name)
        opener = gzip.open if name.endswith(".gz") else open
        try:
            with opener(path, "rt", encoding="utf-8") as lines:
                for number, line in enumerate(lines, 1):
                    if not line.strip():
                        continue
                    try:
                        r = json.loads(line)
                        planner = aliases.get(r["planner"], r["planner"])
                        out[planner][r["episode_id"]] = (1.0 if r["success"] else 0.0, float(r["spl"]))
                    except (ValueError, KeyError, TypeError) as e:
                        hb.fail(f"{path}: line {number}: not a result line ({e})")
        except OSError as e:
            hb.fail(f"{path}: {e.strerror}")
    return out


def paired(a, b, resamples, rng):
    """Mean SPL(a) - SPL(b) over shared episodes and its house-bootstrap interval."""
    shared = sorted(set(a) & set(b))
    if not shared:
        return None
    by_house = collections.defaultdict(list)
    for e in shared:
        by_house[hb.house_of(e)].append(a[e][1] - b[e][1])
    houses = sorted(by_house)
    means = []
    for _ in range(resamples):
        picked = [v for _ in houses for v in by_house[houses[rng.randrange(len(houses))]]]
        means.append(sum(picked) / len(picked))
    mean = sum(a[e][1] - b[e][1] for e in shared) / len(shared)
    lo, hi = hb.interval(means)
    return f"{mean:+.3f} [{lo:+.3f}, {hi:+.3f}]"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("cells", nargs="+", metavar="NAME=DIR")
    parser.add_argument("--alias", action="append", default=[], metavar="DIR:OLD=NEW")
    parser.add_argument("--resamples", type=int, default=2000, help="bootstrap resamples (default 2000)")
    parser.add_argument("--seed", type=int, default=1, help="bootstrap seed (default 1)")
    args = parser.parse_args()
    if args.resamples < 100:
        hb.fail("--resamples: must be at least 100")
    aliases = collections.defaultdict(dict)
    for a in args.alias:
        folder, sep, rename = a.rpartition(":")
        old, eq, new = rename.partition("=")
        if not sep or not eq or not old or not new:
            hb.fail(f"--alias {a}: expected DIR:OLD=NEW")
        aliases[os.path.normpath(folder)][old] = new
    cells = {}
    for c in args.cells:
        name, sep, folders = c.partition("=")
        if not sep or name not in CELLS or not folders:
            hb.fail(f"{c}: expected NAME=DIR[,DIR...] with NAME one of {', '.join(CELLS)}")
        cells[name] = {}
        for folder in folders.split(","):
            for planner, runs in read_folder(folder, aliases[os.path.normpath(folder)]).items():
                if planner in cells[name]:
                    hb.fail(f"{c}: planner '{planner}' is in more than one of its folders")
                cells[name][planner] = runs
    missing = [c for c in CELLS if c not in cells]
    if missing:
        hb.fail(f"missing cells: {', '.join(missing)}")
    planners = sorted(set.intersection(*(set(cells[c]) for c in CELLS)), key=lambda p: (p != "ssr", p))
    rng = random.Random(args.seed)

    print("| planner | " + " | ".join(f"{c}: SR / SPL" for c in CELLS) + " | "
          + " | ".join(f"{e} (dSPL)" for e, _, _ in EFFECTS) + " |")
    print("|---|" + "---:|" * (len(CELLS) + len(EFFECTS)))
    for p in planners:
        row = []
        for c in CELLS:
            r = cells[c][p]
            row.append(f"{100 * sum(v[0] for v in r.values()) / len(r):.1f} / {sum(v[1] for v in r.values()) / len(r):.3f}")
        for _, with_, without in EFFECTS:
            row.append(paired(cells[with_][p], cells[without][p], args.resamples, rng) or "-")
        print(f"| `{p}` | " + " | ".join(row) + " |")
    if "ssr" in planners:
        print()
        print("| `ssr` minus | " + " | ".join(f"{c} (dSPL)" for c in CELLS) + " |")
        print("|---|" + "---:|" * len(CELLS))
        for p in planners:
            if p == "ssr":
                continue
            print(f"| `{p}` | " + " | ".join(paired(cells[c]["ssr"], cells[c][p], args.resamples, rng) or "-"
                                            for c in CELLS) + " |")
    n = len(set.intersection(*(set(cells[c][planners[0]]) for c in CELLS))) if planners else 0
    print(f"\n{n} episodes in every cell; intervals: 95 % percentile bootstrap over houses, {args.resamples} resamples,"
          f" seed {args.seed}.")


if __name__ == "__main__":
    main()
