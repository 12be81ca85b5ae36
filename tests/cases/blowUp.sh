#!/bin/bash
# A NaN in the particles stops the run with the step, the time, the particle and the
# reason, exit code 2, and keeps the last good time folder (here the start).
. "$(dirname "$0")/caseFunctions" "$1" "$2" blowUp
cp -r "$SRC/tutorials/hydrostaticTank/"{system,constant} "$WORK/"
cd "$WORK"
blockParticles > log.blockParticles
"$PY" - <<'PYEOF'
import vtk
r = vtk.vtkXMLPolyDataReader(); r.SetFileName("0/particles.vtp"); r.Update()
o = r.GetOutput(); ids = o.GetPointData().GetArray("id"); types = o.GetPointData().GetArray("type")
v = o.GetPointData().GetArray("velocity")
for i in range(o.GetNumberOfPoints()):
    if types.GetValue(i) == 0 and ids.GetValue(i) == 700:
        v.SetTuple3(i, float("nan"), 0, 0)
w = vtk.vtkXMLPolyDataWriter(); w.SetFileName("0/particles.vtp"); w.SetInputData(o); w.Write()
PYEOF
cp 0/particles.vtp start.vtp
rc=0; sphWaveFoam > log.sphWaveFoam 2>&1 || rc=$?
[ $rc -eq 2 ] || { tail log.sphWaveFoam; fail "exit code $rc, expected 2"; }
grep -q "start time 0 is not a valid state" log.sphWaveFoam || fail "the invalid start is not reported"
grep -q "particle 700 at" log.sphWaveFoam || fail "the message does not name particle 700"
grep -q "not a number" log.sphWaveFoam || fail "the message does not give the reason"
cmp -s 0/particles.vtp start.vtp || fail "the start time was changed"
[ "$(ls -d [0-9]* | wc -l)" -eq 1 ] || fail "a time folder was written after the blow-up"

# A sound speed far too small for the depth: the start's hydrostatic density is
# outside the band, and the run refuses to start.
cp system/sphSchemes sphSchemes.orig
rm -rf [0-9]*; blockParticles > log.blockParticles
sed -i 's/coefficient 10;/coefficient 1.2;/' system/sphSchemes
rc=0; sphWaveFoam > log.sphWaveFoam.2 2>&1 || rc=$?
[ $rc -eq 2 ] || { tail log.sphWaveFoam.2; fail "exit code $rc, expected 2 for a density outside the band"; }
grep -q "outside the band" log.sphWaveFoam.2 || fail "the density reason is not given"

# A surface particle thrown upwards at 10 m/s tears away from the water mid-run: the run stops
# with the step, the time and the particle, and the times written before stay.
cp sphSchemes.orig system/sphSchemes
rm -rf [0-9]*; blockParticles > log.blockParticles
setEntry system/controlDict writeInterval 0.0005
thrown=$("$PY" - <<'PYEOF'
import vtk
r = vtk.vtkXMLPolyDataReader(); r.SetFileName("0/particles.vtp"); r.Update()
o = r.GetOutput(); pd = o.GetPointData()
best = max((o.GetPoint(i)[2] - abs(o.GetPoint(i)[0] - 0.5), i) for i in range(o.GetNumberOfPoints())
           if pd.GetArray("type").GetValue(i) == 0)[1]
pd.GetArray("velocity").SetTuple3(best, 0, 0, 10.0)
w = vtk.vtkXMLPolyDataWriter(); w.SetFileName("0/particles.vtp"); w.SetInputData(o); w.Write()
print(pd.GetArray("id").GetValue(best))
PYEOF
)
rc=0; sphWaveFoam > log.sphWaveFoam.3 2>&1 || rc=$?
[ $rc -eq 2 ] || { tail log.sphWaveFoam.3; fail "exit code $rc, expected 2 for a particle torn away"; }
grep -qE "blew up at step [0-9]+, time [0-9.e-]+ s" log.sphWaveFoam.3 || fail "no step and time in the message"
grep -q "particle $thrown at" log.sphWaveFoam.3 || fail "the message does not name particle $thrown"
grep -qE "left the domain|outside the band" log.sphWaveFoam.3 || fail "the reason is not given"
last=$(ls -d [0-9]* | sort -g | tail -n 1)
[ "$last" != 0 ] || fail "no time was written before the blow-up"
"$PY" -c "import vtk,sys; r=vtk.vtkXMLPolyDataReader(); r.SetFileName('$last/particles.vtp'); r.Update(); sys.exit(r.GetOutput().GetNumberOfPoints()==0)" \
    || fail "the last good time $last is not readable"
ls -d *.tmp* 2>/dev/null && fail "a temporary folder was left"
echo OK
