#!/usr/bin/env python3
"""Writes a small synthetic BVH in the "studio export" style that the shared corpus lacks:
6 channels at every joint whose position channels repeat the OFFSET (plus a small jitter, so
the replace convention is detected), a different rotation order at each joint (all six orders
appear), large random angles, a branching hierarchy and End Sites.

    make_studio_bvh.py OUT.bvh [--seed N] [--frames N]

Used by tests/external/run-judges.sh to check chaoreo's replace convention and mixed rotation
orders against Blender's importer (which replaces OFFSET) on data made for the purpose.
"""

import argparse
import itertools
import random

ORDERS = ["".join(p) for p in itertools.permutations("XYZ")]
# name, parent, OFFSET (centimetres, Y up)
JOINTS = [
    ("hips", None, (0.0, 90.0, 0.0)),
    ("spine", "hips", (0.0, 10.0, 1.0)),
    ("neck", "spine", (0.0, 30.0, -2.0)),
    ("lArm", "spine", (15.0, 25.0, 0.0)),
    ("lHand", "lArm", (25.0, 0.0, 0.0)),
    ("rLeg", "hips", (-9.0, -5.0, 0.0)),
    ("rFoot", "rLeg", (0.0, -80.0, 3.0)),
]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out")
    parser.add_argument("--seed", type=int, default=7)
    parser.add_argument("--frames", type=int, default=30)
    args = parser.parse_args()
    rng = random.Random(args.seed)

    order_of = {name: ORDERS[i % len(ORDERS)] for i, (name, _, _) in enumerate(JOINTS)}
    children = {name: [j for j in JOINTS if j[1] == name] for name, _, _ in JOINTS}
    lines = ["HIERARCHY"]
    depth_first = []

    def emit(joint, depth):
        name, parent, offset = joint
        depth_first.append(joint)
        pad = "  " * depth
        lines.append(f"{pad}{'ROOT' if parent is None else 'JOINT'} {name}")
        lines.append(pad + "{")
        lines.append(f"{pad}  OFFSET {offset[0]:.6f} {offset[1]:.6f} {offset[2]:.6f}")
        rotations = " ".join(axis + "rotation" for axis in order_of[name])
        lines.append(f"{pad}  CHANNELS 6 Xposition Yposition Zposition {rotations}")
        if not children[name]:
            lines.extend([pad + "  End Site", pad + "  {", pad + "    OFFSET 0.0 4.0 2.0", pad + "  }"])
        for child in children[name]:
            emit(child, depth + 1)
        lines.append(pad + "}")

    emit(JOINTS[0], 0)
    lines.extend(["MOTION", f"Frames: {args.frames}", "Frame Time: 0.0333333"])
    for _ in range(args.frames):
        row = []
        for _, _, offset in depth_first:
            row.extend(offset[axis] + rng.uniform(-1.0, 1.0) for axis in range(3))
            row.extend(rng.uniform(-170.0, 170.0) for _ in range(3))
        lines.append(" ".join(f"{v:.6f}" for v in row))
    with open(args.out, "w", encoding="ascii", newline="\n") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
