"""Does a demonstration file hold the states where a policy trained on it gets stuck?

    python3 examples/demo_coverage.py DEMOS.h5 [DEMOS.h5 ...] [--near 0.32] [--stall 5]

Needs h5py (Debian: python3-h5py, installed by scripts/install-deps.sh). A policy that walks into an
obstacle is held by the footstep controller's CBF at 0.30 m from it (r_robot 0.25 m + 0.05 m) and,
if it keeps commanding a subgoal through it, stands there with a growing stall count. For each
file this prints, over the rows' observed states (`observations/scalars`): the smallest obstacle
distance d_o, how many rows have d_o below 0.32 / 0.35 / 0.40 m, how many have a stall count
(steps since the goal distance last fell by 5 cm) of at least `--stall`, and how many are
"stands": d_o below `--near` and stall count at least `--stall`. Then how many of the stands are
followed, within the same episode, by a row whose stall count is back at 0 (a recovery the data
shows). The perturbation attributes of `carrot collect` (action_noise, greedy_chance,
greedy_steps) are printed with each file; files without them are plain expert data.
"""
import argparse
import sys

import numpy as np

try:
    import h5py
except ImportError:
    sys.exit("demo_coverage.py: needs h5py (Debian: python3-h5py; scripts/install-deps.sh installs it)")


def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def coverage(path, near, stall):
    """The figures of one file, as a dict."""
    with h5py.File(path, "r") as f:
        if "observations/scalars" not in f:
            raise ValueError(f"{path}: not a carrot demonstration file (no observations/scalars)")
        names = text(f.attrs["scalar_names"]).split(",")
        scalars = f["observations/scalars"][:]
        episode = f["infos/episode"][:]
        attributes = {key: text(f.attrs[key]) for key in ("action_noise", "greedy_chance", "greedy_steps")
                      if key in f.attrs}
    if "stall_steps" not in names:
        raise ValueError(f"{path}: field scalar_names has no stall_steps (observation version 2 file); "
                         "re-collect it with this carrot")
    d_o = scalars[:, names.index("d_o")]
    stalls = scalars[:, names.index("stall_steps")]
    stands = np.flatnonzero((d_o < near) & (stalls >= stall))
    recovered = 0
    for row in stands:
        later = np.flatnonzero((episode[row + 1:] == episode[row]) & (stalls[row + 1:] == 0))
        recovered += later.size > 0
    return {"rows": len(d_o), "attributes": attributes, "min_d_o": float(d_o.min()),
            "below": [int((d_o < limit).sum()) for limit in (0.32, 0.35, 0.40)],
            "stalled": int((stalls >= stall).sum()), "stands": len(stands), "recovered": recovered}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("files", nargs="+")
    parser.add_argument("--near", type=float, default=0.32, help="a stand's largest d_o, m")
    parser.add_argument("--stall", type=int, default=5, help="a stand's smallest stall count, steps")
    args = parser.parse_args()
    print(f"| file | perturbation | rows | min d_o (m) | d_o < 0.32 / 0.35 / 0.40 m | stall >= {args.stall} | "
          f"stands (d_o < {args.near} m, stall >= {args.stall}) | of them followed by a recovery |")
    print("|---|---|---|---|---|---|---|---|")
    for path in args.files:
        try:
            c = coverage(path, args.near, args.stall)
        except (OSError, ValueError, KeyError) as error:
            sys.exit(f"demo_coverage.py: {error}")
        perturbation = ", ".join(f"{k} {v}" for k, v in c["attributes"].items()) or "none recorded"
        print(f"| {path} | {perturbation} | {c['rows']} | {c['min_d_o']:.3f} | "
              f"{' / '.join(str(n) for n in c['below'])} | {c['stalled']} | {c['stands']} | {c['recovered']} |")


if __name__ == "__main__":
    main()
