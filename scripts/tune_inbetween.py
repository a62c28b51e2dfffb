#!/usr/bin/env python3
"""Chooses the in-betweening fill's parameters by cross-validation inside the training clips.

Never reads a test clip: each fold trains on some of the given training clips and scores on
the others (`chaoreo-cli eval-inbetween --methods interpolation,chaoreo --json`). The score of
a setting is the mean over folds and over gap lengths 15, 30, 45 of
L2P / L2P(SLERP) + NPSS / NPSS(SLERP) (lower is better; 2 = as good as SLERP).
Search: coordinate descent, one parameter at a time over its grid, from the start values.
Folds: each clip held out once, or with --halves the first half of every training clip
against the second half (both ways), so that every dancer is in every fold's training set.

  scripts/tune_inbetween.py --cli build/ci/app/chaoreo-cli --source-fps 60 \\
      --clips $S/60_01_scaled.bvh $S/61_01_scaled.bvh      # folds: each clip held out once

Prints each setting's score, then the best values (docs/search.md, "Choosing parameters").
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

GRID = {
    "detail-gain": [0.1, 0.2, 0.3, 0.5, 0.75],
    "root-gain": [0.0, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0],
    "root-yaw-gain": [-1, 0.0, 0.1, 0.3],  # -1: the root's turn takes root-gain too
    "root-travel-gain": [0.0, 0.2, 0.3, 0.5, 1.0],
    "seam-half-life": [0.1, 0.2, 0.4],
    "body-weight": [0, 0.3, 1, 3],
    "parent-walk-factor": [0.2, 0.5, 1.0],
    "travel-weight": [0, 30, 100, 300],
    "velocity-weight": [30, 100, 300],
    "likelihood-weight": [0, 0.03, 0.1],
    "coordination-weight": [0, 0.1, 0.3],
    "straight-weight": [0, 0.3, 1],
}


def folds(clips):
    """Each clip held out once; the rest train. With --halves: clips given as (first, second)
    halves; train on every first half and score on every second half, then the other way."""
    if clips and isinstance(clips[0], tuple):
        yield [a for a, _ in clips], [b for _, b in clips]
        yield [b for _, b in clips], [a for a, _ in clips]
        return
    for i, held in enumerate(clips):
        yield [c for j, c in enumerate(clips) if j != i], [held]


def halves(cli, clips, folder):
    """Each training clip cut in two halves (chaoreo-cli export --range), as BVH in `folder`."""
    out = []
    for path in clips:
        frames = 0
        with open(path) as f:
            for line in f:
                if line.startswith("Frames:"):
                    frames = int(line.split()[1])
                    break
        name = os.path.splitext(os.path.basename(path))[0]
        parts = []
        for k, (a, b) in enumerate([(0, frames // 2 - 1), (frames // 2, frames - 1)]):
            target = os.path.join(folder, f"{name}_half{k}.bvh")
            subprocess.run([cli, "export", path, "--range", f"{a}:{b}", "-o", target], check=True,
                           capture_output=True)
            parts.append(target)
        out.append(tuple(parts))
    return out


def score(cli, clips, extra, setting, lengths, cache):
    key = tuple(sorted(setting.items()))
    if key in cache:
        return cache[key]
    ratios = []
    for train, test in folds(clips):
        cmd = [cli, "eval-inbetween", "--train", *train, "--test", *test, "--json",
               "--methods", "interpolation,chaoreo", "--lengths", ",".join(map(str, lengths))] + extra
        for k, v in setting.items():
            cmd += ["--" + k, str(v)]
        out = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
        rows = {(r["method"], r["length"]): r for r in out["rows"]}
        for n in lengths:
            s, c = rows[("interpolation", n)], rows[("chaoreo", n)]
            ratios.append(c["l2p"] / s["l2p"] + c["npss"] / max(s["npss"], 1e-9))
    value = sum(ratios) / len(ratios)
    cache[key] = value
    print(f"{value:.4f}  {setting}", flush=True)
    return value


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--cli", required=True)
    p.add_argument("--clips", nargs="+", required=True, help="training clips only")
    p.add_argument("--source-fps", type=float, default=0)
    p.add_argument("--lengths", default="15,30,45")
    p.add_argument("--rounds", type=int, default=1)
    p.add_argument("--halves", action="store_true",
                   help="folds: first halves of every clip vs second halves (both ways)")
    p.add_argument("--only", nargs="*", help="parameters to tune (default: all in GRID)")
    p.add_argument("--start", default="{}", help="JSON start values, e.g. '{\"detail-gain\": 1}'")
    a = p.parse_args()
    extra = ["--source-fps", str(a.source_fps)] if a.source_fps else []
    lengths = [int(x) for x in a.lengths.split(",")]
    names = a.only or list(GRID)
    setting = json.loads(a.start)
    cache = {}
    folder = tempfile.mkdtemp(prefix="chaoreo-tune-")
    clips = halves(a.cli, a.clips, folder) if a.halves else a.clips
    a.clips = clips
    best = score(a.cli, a.clips, extra, setting, lengths, cache)
    for _ in range(a.rounds):
        for name in names:
            for value in GRID[name]:
                trial = dict(setting, **{name: value})
                s = score(a.cli, a.clips, extra, trial, lengths, cache)
                if s < best - 1e-4:
                    best, setting = s, trial
    print(json.dumps({"best": best, "setting": setting}))


if __name__ == "__main__":
    sys.exit(main())
