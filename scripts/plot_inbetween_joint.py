#!/usr/bin/python3
"""One joint's angle across a gap for the truth, SLERP and Chaoreo (docs/search.md figure).

Reads the BVH files `chaoreo-cli eval-inbetween --write-window I --write-dir DIR` wrote
(truth_N.bvh, interpolation_N.bvh, chaoreo_N.bvh, ...) and plots one rotation channel of one
joint over the window's first frames, the gap shaded. Needs python3-matplotlib (Debian).

  scripts/plot_inbetween_joint.py DIR --length 30 --joint rForeArm --channel Xrotation \\
      --out docs/images/inbetween-joint-angle.png
"""
import argparse
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def channel_column(path, joint, channel):
    """Values of one channel of one joint, per frame."""
    with open(path) as f:
        lines = f.read().splitlines()
    column, current, found = 0, None, None
    i = 0
    while not lines[i].strip().startswith("MOTION"):
        words = lines[i].split()
        if words and words[0] in ("ROOT", "JOINT"):
            current = words[1]
        elif words and words[0] == "End":
            current = None
        elif words and words[0] == "CHANNELS":
            names = words[2:]
            if current == joint and channel in names:
                found = column + names.index(channel)
            column += len(names)
        i += 1
    if found is None:
        raise SystemExit(f"{path}: no channel {channel} on joint {joint}")
    frames = [line.split() for line in lines[i + 3:] if line.strip()]
    return [float(row[found]) for row in frames]


def unwrap(values):
    out = [values[0]]
    for v in values[1:]:
        while v - out[-1] > 180:
            v -= 360
        while v - out[-1] < -180:
            v += 360
        out.append(v)
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("dir")
    p.add_argument("--length", type=int, default=30)
    p.add_argument("--joint", required=True)
    p.add_argument("--channel", default="Xrotation")
    p.add_argument("--context", type=int, default=10)
    p.add_argument("--methods", default="interpolation:SLERP,interpolation+seams:SLERP + seams,chaoreo:Chaoreo")
    p.add_argument("--out", required=True)
    a = p.parse_args()
    last = a.context + a.length + 1
    truth = unwrap(channel_column(f"{a.dir}/truth_{a.length}.bvh", a.joint, a.channel))[:last + 5]
    plt.figure(figsize=(8, 4))
    plt.axvspan(a.context - 0.5, a.context + a.length - 0.5, color="0.92", label="gap")
    plt.plot(range(len(truth)), truth, "k-", lw=2.5, label="truth")
    styles = ["--", "-.", "-"]
    for k, item in enumerate(a.methods.split(",")):
        name, label = item.split(":")
        v = unwrap(channel_column(f"{a.dir}/{name}_{a.length}.bvh", a.joint, a.channel))[:last]
        plt.plot(range(len(v)), v, styles[k % 3], lw=1.8, label=label)
    plt.xlabel("frame (30 fps)")
    plt.ylabel(f"{a.joint} {a.channel} (degrees)")
    plt.title(f"{a.length}-frame gap: one joint's angle")
    plt.legend()
    plt.tight_layout()
    plt.savefig(a.out, dpi=110)


if __name__ == "__main__":
    main()
