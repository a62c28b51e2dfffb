#!/usr/bin/env python3
"""README's in-betweening tables: salsa (train 60_01 + 61_01, test 60_10 + 61_10) and the four
modern-dance folds (train on three clips, test on the fourth) and their mean, every row of
`chaoreo-cli eval-inbetween` as a markdown table (L2P and NPSS at 5/15/30/45 frames); with
--dancer also what a dancer sees (docs/search.md: foot skate, seam velocity jump, jerk, nearest
training posture, each beside the ground truth's), salsa and the mean of the modern-dance folds.

  scripts/inbetween_tables.py --cli build/ci/app/chaoreo-cli [--corpus /work/shared/corpus] [--dancer] [-- extra eval options]
"""
import argparse
import json
import os
import subprocess

LENGTHS = [5, 15, 30, 45]


def run(cli, train, test, extra):
    cmd = [cli, "eval-inbetween", "--train", *train, "--test", *test, "--json"] + extra
    return json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)


def table(title, results):
    """results: list of eval JSON outputs; rows are averaged over them (the folds)."""
    methods = []
    for r in results[0]["rows"]:
        if r["method"] not in methods:
            methods.append(r["method"])
    print(f"\n{title}\n")
    print("| method | " + " | ".join(f"L2P {n}" for n in LENGTHS) + " | " +
          " | ".join(f"NPSS {n}" for n in LENGTHS) + " |")
    print("|---" * (1 + 2 * len(LENGTHS)) + "|")
    for m in methods:
        cells = []
        for metric in ("l2p", "npss"):
            for n in LENGTHS:
                values = [row[metric] for res in results for row in res["rows"]
                          if row["method"] == m and row["length"] == n]
                v = sum(values) / len(values)
                cells.append(f"{v:.3f}" if metric == "l2p" else f"{v:.4f}")
        print(f"| {m} | " + " | ".join(cells) + " |")


DANCER = [("foot_skate", "skate", "{:.3f}"), ("seam_velocity_jump", "seam jump", "{:.3f}"),
          ("jerk", "jerk", "{:.0f}"), ("nearest_training_deg", "NN°", "{:.1f}")]


def dancer_table(title, results, methods=("zero-velocity", "interpolation", "interpolation+seams",
                                          "chaoreo")):
    """Dancer metrics per method and length, beside the truth's, averaged over `results`."""
    print(f"\n{title}\n")
    print("| method | n | " + " | ".join(f"{h} | truth" for _, h, _ in DANCER) + " |")
    print("|---" * (2 + 2 * len(DANCER)) + "|")
    for n in LENGTHS:
        for m in methods:
            rows = [row for res in results for row in res["rows"]
                    if row["method"] == m and row["length"] == n]
            if not rows:
                continue
            cells = []
            for key, _, fmt in DANCER:
                cells.append(fmt.format(sum(r[key] for r in rows) / len(rows)))
                cells.append(fmt.format(sum(r["truth"][key] for r in rows) / len(rows)))
            print(f"| {m} | {n} | " + " | ".join(cells) + " |")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--cli", required=True)
    p.add_argument("--corpus", default=os.environ.get("CHAOREO_CORPUS", "../shared/corpus"))
    p.add_argument("--dancer", action="store_true", help="also the dancer-metric tables")
    p.add_argument("extra", nargs="*")
    a = p.parse_args()
    s = os.path.join(a.corpus, "cmu-salsa-beemsoft")
    salsa = run(a.cli, [f"{s}/60_01_scaled.bvh", f"{s}/61_01_scaled.bvh"],
                [f"{s}/60_10_scaled.bvh", f"{s}/61_10_scaled.bvh"], ["--source-fps", "60"] + a.extra)
    table("Salsa, train 60_01 + 61_01, test 60_10 + 61_10 (28 windows)", [salsa])
    m = os.path.join(a.corpus, "cmu-modern-dance-iclone")
    clips = ["005_02", "005_11", "005_16", "005_17"]
    folds = []
    for held in clips:
        out = run(a.cli, [f"{m}/{c}.bvh" for c in clips if c != held], [f"{m}/{held}.bvh"], a.extra)
        table(f"Modern dance, test {held} ({out['rows'][0]['windows']} windows)", [out])
        folds.append(out)
    table("Modern dance, mean of the four folds", folds)
    if a.dancer:
        dancer_table("Salsa, what a dancer sees", [salsa])
        dancer_table("Modern dance, what a dancer sees (mean of the four folds)", folds)


if __name__ == "__main__":
    main()
