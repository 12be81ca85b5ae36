#!/usr/bin/python3
"""The scaling model of docs/parallel.md for slabs along x: time per step and parallel
efficiency of a 2-D tank of N particles in columns of D on P ranks.

    bench/mpi/scalingModel.py [--particles 1e7] [--depth 1230] [--ranks 1,2,4,16,64,256]
                              [--latency 2e-6] [--bandwidth 10e9] [--rate 1.77e6] [...]

Every input is an option (the defaults are the assumptions stated in docs/parallel.md),
so the table can be redone with the figures measured on a cluster or by
bench/mpi/haloExchange.sh. Prints a Markdown table.
"""
import argparse
import math


def step(N, D, P, a):
    """Per rank: (slab columns, owned, ghosts, bytes per step, compute s, comm s, efficiency)."""
    columns = N / D
    s = columns / P                               # slab width in columns
    n = N / P
    if P == 1:
        t1 = N / a.rate
        return s, n, 0, 0, t1, 0.0, 1.0
    H = 2 * a.ghostColumns * D                    # ghosts of an interior slab: both sides
    nMax = (s + a.columnsOff) * D                 # the largest slab: whole columns off the ideal
    compute = (nMax + a.ghostCost * H) / a.rate
    bytesPerStep = a.exchanges * a.fields * 8 * H
    exchanges = a.exchanges * (a.latency + a.fields * 8 * H / a.bandwidth)
    reductions = a.reductions * math.log2(P) * a.latency
    # Every rebuildEvery steps: counts by all-to-all (P latencies), full records of the ghosts.
    rebuild = (P * a.latency + a.recordBytes * H / a.bandwidth) / a.rebuildEvery
    comm = exchanges + reductions + rebuild
    return s, n, H, bytesPerStep, compute, comm, (N / a.rate) / (P * (compute + comm))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--particles", type=float, default=1e7)
    p.add_argument("--depth", type=float, default=1230, help="particles per column (depth / dx)")
    p.add_argument("--ranks", default="1,2,4,16,64,256")
    p.add_argument("--rate", type=float, default=1.77e6, help="particle-steps/s of one rank (2 threads, measured)")
    p.add_argument("--ghostColumns", type=float, default=4, help="columns per side within the halo width (4.3 dx: 4)")
    p.add_argument("--ghostCost", type=float, default=0.15, help="a ghost's compute cost, in owned particles")
    p.add_argument("--columnsOff", type=float, default=1, help="columns the largest slab holds beyond the ideal")
    p.add_argument("--exchanges", type=float, default=8, help="halo refreshes per step")
    p.add_argument("--fields", type=float, default=4.75, help="doubles per ghost per refresh, on average")
    p.add_argument("--reductions", type=float, default=3, help="allreduces per step")
    p.add_argument("--rebuildEvery", type=float, default=20, help="steps between neighbour searches")
    p.add_argument("--recordBytes", type=float, default=96, help="bytes of a ghost as built")
    p.add_argument("--latency", type=float, default=2e-6, help="message latency [s]")
    p.add_argument("--bandwidth", type=float, default=10e9, help="bandwidth per rank [B/s]")
    a = p.parse_args()
    print(f"N = {a.particles:.3g}, D = {a.depth:.0f} per column, {a.particles / a.depth:.0f} columns; "
          f"latency {a.latency * 1e6:.3g} us, bandwidth {a.bandwidth / 1e9:.3g} GB/s\n")
    print("| ranks | slab [columns] | owned per rank | ghosts per rank | ghosts / owned | halo MB per step "
          "| compute ms | communication ms | efficiency |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for P in (int(r) for r in a.ranks.split(",")):
        s, n, H, b, tc, tm, e = step(a.particles, a.depth, P, a)
        print(f"| {P} | {s:.1f} | {n:,.0f} | {H:,.0f} | {H / n:.3f} | {b / 1e6:.2f} | {tc * 1e3:.1f} | {tm * 1e3:.3f} "
              f"| {e:.3f} |")


if __name__ == "__main__":
    main()
