#!/usr/bin/python3
"""kill -9 of sphWaveFoam while it writes, again and again.

    /usr/bin/python3 killDuringWrites.py <caseDir> <kills> <maxLaunches>

Each launch continues the case (startFrom latestTime); as soon as a temporary of a write
appears in the case folder (<time>.tmp.<pid>/, <case>.pvd.tmp.<pid>) the solver is killed
after a random delay of 0 to 100 ms (a write of this case, fsync included, takes tens of ms), so the
kills land in the VTK write, the uniform/time write, the renames or the .pvd update. A kill counts when a temporary
still existed at that instant. Every fourth launch is instead killed at a random moment
of its first second. Stops after <kills> counted kills; fails if <maxLaunches> launches
do not give them."""

import os
import random
import signal
import subprocess
import sys
import time


def temporaries(case):
    """The temporaries in the case folder, as (name, inode): a name left by an earlier kill
    and written afresh (removed, then made again) comes back with another inode."""
    try:
        return {(e.name, e.inode()) for e in os.scandir(case) if ".tmp" in e.name}
    except FileNotFoundError:        # an entry renamed away while listing
        return set()


def main():
    case, wanted, launches = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    random.seed(int(os.environ.get("SWF_KILL_SEED", "12345")))
    counted = 0
    for launch in range(1, launches + 1):
        stale = temporaries(case)
        writing = lambda: bool(temporaries(case) - stale)
        p = subprocess.Popen(["sphWaveFoam"], cwd=case, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        if launch % 4 == 0:
            time.sleep(random.uniform(0.0, 1.0))
        else:
            deadline = time.monotonic() + 20
            while not writing() and p.poll() is None and time.monotonic() < deadline:
                time.sleep(0.00005)
            time.sleep(random.uniform(0.0, 0.1))
        hit = writing()
        if p.poll() is not None:
            sys.exit(f"killDuringWrites.py: launch {launch}: sphWaveFoam ended by itself (status {p.returncode})")
        os.kill(p.pid, signal.SIGKILL)
        p.wait()
        counted += hit
        print(f"launch {launch}: killed {'during a write' if hit else 'between writes'}"
              f" (pid {p.pid}); left: {sorted(n for n, _ in temporaries(case)) or 'nothing'}")
        if counted >= wanted:
            print(f"{counted} kills during writes in {launch} launches")
            return
    sys.exit(f"killDuringWrites.py: only {counted} of {wanted} kills landed during a write in {launches} launches")


if __name__ == "__main__":
    main()
