"""The rounds of bench/compare_yade.sh: per round, both engines' particle-steps per second at
1 and 2 threads and their ratio, and stalkdem's two-thread figure over its one-thread one (from
two runs, and from one run interleaving the two, where the output has it); then the median and
range of each ratio over the rounds.

    summarize_rounds.py OUT ROUNDS   (OUT holds stalk_bench_R.json and yade_R.txt, R = 1..ROUNDS,
                                      and stalk_interleaved_R.json where the round ran it)
"""
import json
import os
import statistics
import sys


def read_round(out, r):
    with open(f"{out}/stalk_bench_{r}.json") as f:
        runs = json.load(f)["benchmarks"]
    if os.path.exists(f"{out}/stalk_interleaved_{r}.json"):
        with open(f"{out}/stalk_interleaved_{r}.json") as f:
            runs += json.load(f)["benchmarks"]
    ours = {int(b["name"].split("/")[1]): b for b in runs
            if b["name"].startswith("BM_BendDefault/")}
    interleaved = [b for b in runs if b["name"].startswith("BM_BendInterleaved")]
    if interleaved:  # its own file, or beside BM_BendDefault in rounds of an earlier script
        ours["interleaved"] = interleaved[0]
    yade = {}
    with open(f"{out}/yade_{r}.txt") as f:
        for line in f:
            y = json.loads(line.split(" ", 1)[1])
            yade[y["threads"]] = y
    return ours, yade


def spread(values):
    return (f"median {statistics.median(values):.2f} (range {min(values):.2f} to "
            f"{max(values):.2f}, {len(values)} round{'s' if len(values) > 1 else ''})")


def main(out, rounds):
    ratio, scaling, interleaved = {}, [], []
    print(f"{'round':>5} {'threads':>7} {'stalkdem p-steps/s':>19} {'YADE p-steps/s':>15} "
          f"{'ratio':>6}")
    for r in range(1, rounds + 1):
        ours, yade = read_round(out, r)
        for t in sorted(k for k in ours if isinstance(k, int)):
            o = ours[t]["particle_steps/s"]
            y = yade.get(t, {}).get("particle_steps_per_s", float("nan"))
            ratio.setdefault(t, []).append(o / y)
            print(f"{r:>5} {t:>7} {o:>19.3e} {y:>15.3e} {o / y:>6.2f}")
        scaling.append(ours[2]["particle_steps/s"] / ours[1]["particle_steps/s"])
        print(f"{r:>5}   stalkdem 2 threads / 1 thread: {scaling[-1]:.2f}")
        if "interleaved" in ours:
            interleaved.append(ours["interleaved"]["2_over_1"])
            print(f"{r:>5}   stalkdem 2 threads / 1 thread, interleaved in one run: "
                  f"{interleaved[-1]:.2f} (median of neighbouring slices "
                  f"{ours['interleaved']['2_over_1_median_slice']:.2f})")
    for t in sorted(ratio):
        print(f"ratio to YADE, {t} thread{'s' if t > 1 else ''}: {spread(ratio[t])}")
    print(f"stalkdem 2 threads / 1 thread: {spread(scaling)}")
    if interleaved:
        print(f"stalkdem 2 threads / 1 thread, interleaved in one run: {spread(interleaved)}")
    ours, yade = read_round(out, rounds)
    print(f"indenter force at the end: stalkdem {ours[1]['indenter_force_N']:.3f} N "
          f"(Hertz–Mindlin contacts), YADE "
          f"{abs(yade[1].get('indenter_force_y', float('nan'))):.3f} N (linear contacts)")


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]))
