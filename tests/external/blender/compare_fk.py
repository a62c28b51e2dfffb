#!/usr/bin/env python3
"""Compares an external tool's joint world positions with `chaoreo-cli fk`.

    compare_fk.py JUDGE.json --cli chaoreo-cli --file FILE [--positions auto|additive|replace]
                  [--tolerance 1e-3] [--label TEXT] [--expect-disagreement]
                  [--allow-missing-end-sites]

JUDGE.json is what tests/external/blender/import_fk.py or tests/external/three/bvh_fk.mjs wrote:
    {"tool", "file", "frames", "samples": [{"frame", "joints": {name: xyz},
                                            "end_sites": {"<joint>_End": xyz},   (three.js)
                                            "tails": {bone: xyz}}]}               (Blender)
FILE is the file chaoreo-cli reads (for an exported file judged by Blender, the source clip).

Every joint of chaoreo's FK must appear in the judge's output under the same name. End sites
are compared with the judge's end site of the same name, or with the tail of the Blender bone of
the end site's joint (Blender puts a leaf bone's tail at its End Site), or with a node of that
name (an exported glTF); --allow-missing-end-sites lets a file hold none. End sites shorter than
1e-3 file units are not compared with Blender tails: Blender's importer lengthens such zero-length
bones by global_scale / 10 along Y (import_bvh.py), so their tails are not the file's end sites.

The error is the largest distance between the two positions of one point, over all points and
sampled frames, divided by the skeleton's height: the extent of the rest pose (joints placed by
their OFFSETs, from `chaoreo-cli info --json`) along its axis of greatest extent. Exit status 1
when that ratio exceeds the tolerance (with --expect-disagreement, a control: when it does not),
2 on a usage or mapping error.

Prints one line starting "RESULT" that tests/external/run-judges.sh collects.
"""

import argparse
import json
import math
import subprocess
import sys

BLENDER_MIN_BONE_LENGTH = 1e-3  # import_bvh.py: length <= 0.001 * global_scale is "zero length"


def run_cli(cli, args):
    done = subprocess.run([cli, *args], capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"compare_fk: {cli} {' '.join(args)} failed ({done.returncode}):\n{done.stderr}")
    return json.loads(done.stdout)


def rest_height(info):
    """Extent of the rest pose along its axis of greatest extent (joints only)."""
    by_name = {}
    points = []
    for joint in info["joint_list"]:
        parent = by_name.get(joint["parent"]) if joint["parent"] is not None else [0.0, 0.0, 0.0]
        position = [p + o for p, o in zip(parent, joint["offset"])]
        by_name[joint["name"]] = position
        points.append(position)
    return max(max(p[a] for p in points) - min(p[a] for p in points) for a in range(3))


def distance(a, b):
    return math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("judge")
    parser.add_argument("--cli", required=True)
    parser.add_argument("--file", required=True)
    parser.add_argument("--positions", default="auto", choices=["auto", "additive", "replace"])
    parser.add_argument("--tolerance", type=float, default=1e-3)
    parser.add_argument("--label", default="")
    parser.add_argument("--expect-disagreement", action="store_true",
                        help="a control: pass only when the error exceeds the tolerance")
    parser.add_argument("--allow-missing-end-sites", action="store_true",
                        help="for files (glTF) that may hold no node for an end site")
    args = parser.parse_args()

    with open(args.judge, encoding="utf-8") as f:
        judge = json.load(f)
    position_args = ["--positions", args.positions]
    info = run_cli(args.cli, ["info", args.file, "--json", *position_args])["files"][0]
    height = rest_height(info)
    if not height > 0:
        sys.exit(f"compare_fk: {args.file}: rest pose has no extent")
    if judge["frames"] != info["frames"]:
        print(f"compare_fk: {judge['tool']} sees {judge['frames']} frames, chaoreo {info['frames']}",
              file=sys.stderr)
        sys.exit(2)

    worst = (0.0, "", -1)
    compared = 0
    skipped = []
    missing = []
    for sample in judge["samples"]:
        frame = sample["frame"]
        fk = run_cli(args.cli, ["fk", args.file, "--frame", str(frame), "--json", *position_args])
        points = []  # (name, chaoreo xyz, judge xyz)
        for joint in fk["joints"]:
            theirs = sample["joints"].get(joint["name"])
            if theirs is None:
                print(f"compare_fk: {judge['tool']} has no joint '{joint['name']}' "
                      f"(it has {sorted(sample['joints'])[:8]}...)", file=sys.stderr)
                sys.exit(2)
            points.append((joint["name"], joint["position"], theirs))
        joint_positions = {j["name"]: j["position"] for j in fk["joints"]}
        for site in fk["end_sites"]:
            if site["name"] in sample.get("end_sites", {}):
                points.append((site["name"], site["position"], sample["end_sites"][site["name"]]))
            elif site["name"] in sample["joints"]:  # an exporter that writes end sites as nodes
                points.append((site["name"], site["position"], sample["joints"][site["name"]]))
            elif site["joint"] in sample.get("tails", {}):
                if distance(site["position"], joint_positions[site["joint"]]) <= BLENDER_MIN_BONE_LENGTH:
                    skipped.append(site["name"])
                    continue
                points.append((site["name"], site["position"], sample["tails"][site["joint"]]))
            elif args.allow_missing_end_sites:
                missing.append(site["name"])
            else:
                print(f"compare_fk: {judge['tool']} has no end site '{site['name']}'", file=sys.stderr)
                sys.exit(2)
        for name, ours, theirs in points:
            d = distance(ours, theirs)
            compared += 1
            if d > worst[0] or worst[2] < 0:
                worst = (d, name, frame)

    relative = worst[0] / height
    agrees = relative <= args.tolerance
    verdict = "PASS" if agrees != args.expect_disagreement else "FAIL"
    if args.expect_disagreement:
        verdict += " (control, disagreement expected)" if not agrees else " (control agreed)"
    frames = ",".join(str(s["frame"]) for s in judge["samples"])
    skipped_text = f"; {len(set(skipped))} zero-length end sites not compared" if skipped else ""
    if missing:
        skipped_text += f"; {len(set(missing))} end sites absent from the file"
    print(f"RESULT {verdict} {args.label or args.file}: {judge['tool']} vs chaoreo-cli fk "
          f"(positions {fk['position_convention']}), frames {frames}: max |d| = {worst[0]:.3g} "
          f"at {worst[1]} frame {worst[2]}, height {height:.4g}, relative {relative:.2e} "
          f"(tolerance {args.tolerance:g}); {compared} points{skipped_text}")
    return 0 if verdict.startswith("PASS") else 1


if __name__ == "__main__":
    sys.exit(main())
