#!/bin/bash
# Waves that arrive as asked: the flap tank (lambda = 0.25 m, d = lambda, H/lambda = 0.1, the
# tutorial's geometry and preset) at dx = lambda/40 for 12 periods, on one thread (12: with
# waveEnergy's window rules the 2-lambda gauge gets 3 whole periods from 8 T; 10 periods leave
# it less than 2 whole ones).
#   waveAccuracy.sh SOURCE_DIR BINARY_DIR [HEIGHT_TOLERANCE [MIN_DECAY_RATIO]]
# Asserts on waveEnergy's H along the tank (decay.csv, each gauge in its own window: after
# the ramp, the travel at c_g and 2 periods; before the beach reflection returns):
#   |H(lambda) / H_target - 1| <= HEIGHT_TOLERANCE   (default 0.05)
#   H(2 lambda) / H(lambda)    >= MIN_DECAY_RATIO    (default 0.99)
. "$(dirname "$0")/caseFunctions" "$1" "$2" waveAccuracy
tolerance="${3:-0.05}"; minDecay="${4:-0.99}"
export OMP_NUM_THREADS=1
"$SRC/tutorials/flapWaveTank/makeCase" 0.25 -resolution 40 -periods 12 -o "$WORK/case" > /dev/null
cd "$WORK/case"
blockParticles > log.blockParticles
start=$(date +%s)
sphWaveFoam > log.sphWaveFoam 2>&1 || { tail log.sphWaveFoam; fail "sphWaveFoam"; }
echo "sphWaveFoam: $(( $(date +%s) - start )) s on 1 thread"
waveEnergy -noPlots > log.waveEnergy 2>&1 || { tail log.waveEnergy; fail "waveEnergy"; }
decay=$(ls postProcessing/waveEnergy/*/decay.csv | tail -n 1)
"$PY" - "$decay" constant/waveProperties "$tolerance" "$minDecay" <<'PYEOF'
import csv, math, re, sys
decay, props, tol, minDecay = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
text = open(props).read()
H, lam = (float(re.search(r"^\s*" + k + r"\s+([-+0-9.eE]+)\s*;", text, re.M).group(1)) for k in ("waveHeight", "waveLength"))
rows = list(csv.DictReader(open(decay)))
def height(x):
    for r in rows:
        if abs(float(r["x"]) - x) < 1e-6 * lam:
            print(f"gauge {r['gauge']} at x = {float(r['x']) / lam:g} lambda: H = {r['H'] or 'none'} m over "
                  f"{r['t0']} .. {r['t1']} s, {r['waves']} waves ({r['note']})")
            return float(r["H"]) if r["H"] else math.nan
    sys.exit(f"FAIL: {decay} has no gauge at x = {x} m")
H1, H2 = height(lam), height(2 * lam)
errors = []
print(f"H(lambda) / target = {H1 / H:.4f} (allowed {1 - tol:g} .. {1 + tol:g}); "
      f"H(2 lambda) / H(lambda) = {H2 / H1:.4f} (at least {minDecay:g})")
if not abs(H1 / H - 1) <= tol:
    errors.append(f"H(lambda) = {H1} m is not within {100 * tol:g} % of the target {H} m")
if not H2 / H1 >= minDecay:
    errors.append(f"H(2 lambda) / H(lambda) = {H2 / H1:.4f} is below {minDecay}")
if errors:
    sys.exit("FAIL: " + "; ".join(errors))
print("OK")
PYEOF
