#!/usr/bin/env python3
"""The table of run.sh from its samples.tsv
(code, sample, N, steps, wall_s, cpu_s, flowrate, load1).

particle-steps/s of one sample = N * steps / wall, where wall is hopperlab's
/timing/wall_seconds (the whole sample: placement, warm-up, measured window)
and the sum of LAMMPS's "Loop time" over the same steps. On a shared machine
a pinned process still loses its core to others part of the time, so the
table also gives particle-steps per CPU second (hopperlab: user + sys of the
whole process; LAMMPS: loop time x its own "% CPU use").
Spread = sample standard deviation. Ratio: of the means, and the median of
the per-sample ratios (the two codes ran back to back on the same seed).
Flowrate error = standard error sigma / sqrt(s); the flowrates agree when
|Q_h - Q_l| <= sqrt(se_h^2 + se_l^2).
"""
import argparse
import csv
import math
import statistics as st


def sd(v):
    return st.stdev(v) if len(v) > 1 else float("nan")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("tsv", nargs="+", help="samples.tsv of one or more runs (a sample seen twice: the last wins)")
    args = ap.parse_args()
    rows = [r for f in args.tsv for r in csv.DictReader(open(f), delimiter="\t")]
    by = {}
    for r in rows:
        by.setdefault(r["code"], {})[r["sample"]] = r
    out = {}
    print()
    print(f"{'code':<10} {'samples':>7} {'N':>5} {'steps':>8} {'particle-steps/s (wall)':>24} "
          f"{'per CPU second':>22} {'wall/sample':>11} {'Q (1/s) +- s.e.':>17} {'load1':>10}")
    for code in ("hopperlab", "lammps"):
        rs = list(by.get(code, {}).values())
        if not rs:
            continue
        rate = [int(r["N"]) * int(r["steps"]) / float(r["wall_s"]) for r in rs]
        crate = [int(r["N"]) * int(r["steps"]) / float(r["cpu_s"]) for r in rs]
        q = [float(r["flowrate"]) for r in rs]
        load = [float(r["load1"]) for r in rs]
        s = len(rs)
        out[code] = dict(rate=st.mean(rate), rate_sd=sd(rate), crate=st.mean(crate), crate_sd=sd(crate),
                         q=st.mean(q), q_se=sd(q) / math.sqrt(s), s=s)
        o = out[code]
        print(f"{code:<10} {s:>7} {rs[0]['N']:>5} {rs[0]['steps']:>8} {o['rate']:>13.3g} +- {o['rate_sd']:<8.2g} "
              f"{o['crate']:>11.3g} +- {o['crate_sd']:<8.2g} {st.mean(float(r['wall_s']) for r in rs):>9.1f} s "
              f"{o['q']:>8.2f} +- {o['q_se']:<5.2f} {min(load):>4.2f}-{max(load):<4.2f}")
    if "hopperlab" in out and "lammps" in out:
        h, l = out["hopperlab"], out["lammps"]
        paired = [k for k in by["hopperlab"] if k in by["lammps"]]
        def per(k, code, col):
            r = by[code][k]
            return int(r["N"]) * int(r["steps"]) / float(r[col])
        pr = [per(k, "hopperlab", "wall_s") / per(k, "lammps", "wall_s") for k in paired]
        pc = [per(k, "hopperlab", "cpu_s") / per(k, "lammps", "cpu_s") for k in paired]
        print()
        print(f"throughput ratio hopperlab / LAMMPS, wall: {h['rate'] / l['rate']:.2f} (ratio of means), "
              f"{st.median(pr):.2f} (median of {len(pr)} per-sample ratios, range {min(pr):.1f}-{max(pr):.1f})")
        print(f"throughput ratio hopperlab / LAMMPS, CPU:  {h['crate'] / l['crate']:.2f} (ratio of means), "
              f"{st.median(pc):.2f} (median of per-sample ratios, range {min(pc):.1f}-{max(pc):.1f})")
        for label, ratio, rate in (("wall", h["rate"] / l["rate"], h["rate"]), ("CPU", h["crate"] / l["crate"], h["crate"])):
            print(f"targets ({label}): ratio >= 10: " + ("met" if ratio >= 10 else f"missed by {100 * (1 - ratio / 10):.0f}%")
                  + "; hopperlab >= 1e8 particle-steps/s: " + ("met" if rate >= 1e8 else f"missed by {100 * (1 - rate / 1e8):.0f}%"))
        diff = h["q"] - l["q"]
        comb = math.hypot(h["q_se"], l["q_se"])
        if math.isnan(comb):
            verdict = "no standard error from a single sample (use --samples 2 or more)"
        else:
            z = abs(diff) / comb if comb > 0 else float("inf")
            verdict = ("agree within the combined standard error" if z <= 1 else
                       f"differ by {z:.2f} combined standard errors" + (" (within 2)" if z <= 2 else ""))
        print(f"flowrate: hopperlab {h['q']:.2f} +- {h['q_se']:.2f}, LAMMPS {l['q']:.2f} +- {l['q_se']:.2f} 1/s; "
              f"difference {diff:+.2f} +- {comb:.2f}: {verdict}")


if __name__ == "__main__":
    main()
