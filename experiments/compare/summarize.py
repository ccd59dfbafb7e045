#!/usr/bin/env python3
"""The table of run.sh from its samples.tsv (code, sample, N, steps, wall_s, flowrate, load1).

particle-steps/s of one sample = N * steps / wall, where wall is hopperlab's
/timing/wall_seconds (the whole sample: placement, warm-up, measured window)
and LAMMPS's summed "Loop time" of the same steps. Spread = sample standard
deviation; flowrate error = standard error sigma / sqrt(s). The flowrates agree
when |Q_h - Q_l| <= sqrt(se_h^2 + se_l^2).
"""
import argparse
import csv
import math
import statistics as st


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("tsv")
    ap.add_argument("--duration", type=float, default=None)
    args = ap.parse_args()
    rows = list(csv.DictReader(open(args.tsv), delimiter="\t"))
    by = {}
    for r in rows:
        by.setdefault(r["code"], []).append(r)
    out = {}
    print()
    print(f"{'code':<10} {'samples':>7} {'N':>6} {'steps/sample':>12} {'particle-steps/s':>24} "
          f"{'wall/sample (s)':>15} {'Q (1/s)':>18} {'load1':>11}")
    for code in ("hopperlab", "lammps"):
        rs = by.get(code, [])
        if not rs:
            continue
        rate = [int(r["N"]) * int(r["steps"]) / float(r["wall_s"]) for r in rs]
        q = [float(r["flowrate"]) for r in rs]
        wall = [float(r["wall_s"]) for r in rs]
        load = [float(r["load1"]) for r in rs]
        s = len(rs)
        rm, rsd = st.mean(rate), (st.stdev(rate) if s > 1 else float("nan"))
        qm, qse = st.mean(q), (st.stdev(q) / math.sqrt(s) if s > 1 else float("nan"))
        out[code] = (rm, rsd, qm, qse, s)
        print(f"{code:<10} {s:>7} {rs[0]['N']:>6} {rs[0]['steps']:>12} {rm:>12.4g} +- {rsd:<9.2g} "
              f"{st.mean(wall):>15.2f} {qm:>9.2f} +- {qse:<5.2f} {min(load):>5.2f}-{max(load):<5.2f}")
    if "hopperlab" in out and "lammps" in out:
        h, l = out["hopperlab"], out["lammps"]
        ratio = h[0] / l[0]
        # Spread of the ratio of means from the relative spreads (first order).
        rel = math.sqrt((h[1] / h[0]) ** 2 / h[4] + (l[1] / l[0]) ** 2 / l[4]) if h[4] > 1 and l[4] > 1 else float("nan")
        print()
        print(f"throughput ratio hopperlab / LAMMPS: {ratio:.2f} (+- {ratio * rel:.2f}, standard error of the ratio of means)")
        print(f"targets: ratio >= 10: {'met' if ratio >= 10 else f'missed by {100 * (1 - ratio / 10):.0f}%'}; "
              f"hopperlab >= 1e8 particle-steps/s: {'met' if h[0] >= 1e8 else f'missed by {100 * (1 - h[0] / 1e8):.0f}%'}")
        diff = h[2] - l[2]
        comb = math.sqrt(h[3] ** 2 + l[3] ** 2)
        verdict = "agree" if abs(diff) <= comb else "differ"
        print(f"flowrate: hopperlab {h[2]:.2f} +- {h[3]:.2f}, LAMMPS {l[2]:.2f} +- {l[3]:.2f} 1/s; "
              f"difference {diff:+.2f} = {abs(diff) / comb:.2f} combined standard errors: {verdict} "
              f"within 1 sigma{'' if verdict == 'agree' else (' (within 2 sigma)' if abs(diff) <= 2 * comb else '')}")


if __name__ == "__main__":
    main()
