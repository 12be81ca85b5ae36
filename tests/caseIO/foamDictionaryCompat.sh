#!/bin/bash
# Checks that OpenFOAM's own reader (foamDictionary) accepts every dictionary the
# project ships, so a case stays usable with OpenFOAM's tools.
#
#   foamDictionaryCompat.sh <project source dir> [extra dictionary files...]
#
# Checked: every file under tutorials/ and etc/ that starts with a FoamFile
# header, a few sample dictionaries written here in the project's style (so the
# test bites before tutorials exist), and any extra files given.
# Exit 77 (ctest: skipped) when OpenFOAM is not installed.

set -o pipefail

srcDir=${1:?usage: $0 <project source dir> [extra dictionary files...]}
shift
srcDir=$(cd "$srcDir" && pwd) || exit 1

# OpenFOAM's environment (FOAM_ETC...) is needed: without it foamDictionary stops
# with "Could not find mandatory etc entry 'controlDict'". Its bashrc is noisy
# and not written for `set -u`.
for rc in "${FOAM_BASHRC:-}" /usr/share/openfoam/etc/bashrc /usr/lib/openfoam/openfoam*/etc/bashrc /opt/openfoam*/etc/bashrc; do
    if [ -n "$rc" ] && [ -f "$rc" ]; then
        # shellcheck disable=SC1090
        . "$rc" >/dev/null 2>&1
        break
    fi
done
if ! command -v foamDictionary >/dev/null 2>&1 || [ -z "${WM_PROJECT_DIR:-}" ]; then
    echo "foamDictionary not found: skipping"
    exit 77
fi

# True when the first thing in the file, after comments, is a FoamFile header
# (a script that merely mentions FoamFile does not count).
startsWithFoamFile()
{
    awk '
        {
            line = $0
            while (1) {
                if (inComment) {
                    i = index(line, "*/")
                    if (!i) { line = ""; break }
                    line = substr(line, i + 2); inComment = 0
                }
                sub(/^[ \t\r]+/, "", line)
                if (substr(line, 1, 2) == "/*") { line = substr(line, 3); inComment = 1; continue }
                if (substr(line, 1, 2) == "//") line = ""
                break
            }
            if (line != "") { found = (line ~ /^FoamFile([ \t{]|$)/); exit }
        }
        END { exit found ? 0 : 1 }
    ' "$1"
}

# Runs foamDictionary -expand on one file; prints OpenFOAM's complaint and
# returns non-zero if it rejects the file. A file in a case's system/ or
# constant/ folder is read from the case folder, so $FOAM_CASE is the case.
checkFile()
{
    local file=$1 dir runDir rel out
    dir=$(cd "$(dirname "$file")" && pwd)
    case "$(basename "$dir")" in
        system|constant) runDir=$(dirname "$dir"); rel="$(basename "$dir")/$(basename "$file")" ;;
        *)               runDir=$dir;              rel=$(basename "$file") ;;
    esac
    out=$(cd "$runDir" && foamDictionary -expand "$rel" 2>&1)
    local status=$?
    if [ $status -ne 0 ] || grep -q -e "FOAM FATAL" -e "FOAM Warning" <<<"$out"; then
        echo "---- $file (exit $status)"
        grep -v '^|' <<<"$out" | grep -v '^[ \t]*$' | tail -n 15
        return 1
    fi
    return 0
}

tmpDir=$(mktemp -d "${TMPDIR:-/tmp}/foamDictionaryCompat.XXXXXX") || exit 1
trap 'rm -rf "$tmpDir"' EXIT

header()    # object name, location
{
    cat <<EOF
/*--------------------------------*- C++ -*----------------------------------*\\
| sphWaveFoam: SPH numerical wave tank                                        |
\\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    location    "$2";
    object      $1;
}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

EOF
}

mkdir -p "$tmpDir/case/system" "$tmpDir/case/constant"

{ header controlDict system; cat <<'EOF'
application     sphWaveFoam;
startFrom       latestTime;
startTime       0;
endTime         20;
deltaT          1e-4;
writeControl    adjustableRunTime;
writeInterval   0.05;
adjustTimeStep  yes;
maxCo           0.2;

functions
{
    gauges
    {
        type            waveGauges;
        libs            ("libswfFunctionObjects.so");
        writeInterval   0.01;
        gauges
        (
            (2 0 0.5)
            (4.5 0 0.5)
            (6 0 0.5)
        );
    }
    forces
    {
        type            forces;
        patches         (structure);
        CofR            (5 0 0);
        enabled         false;
    }
}

// ************************************************************************* //
EOF
} > "$tmpDir/case/system/controlDict"

{ header blockParticlesDict system; cat <<'EOF'
dx              0.01;
g               (0 -9.81 0);

regions
{
    water
    {
        type        box;
        min         (0 0 0);
        max         (10 0 0.6);
        fluid       true;
        velocity    (0 0 0);
    }
    paddle
    {
        type        box;
        min         (-0.05 0 0);
        max         (0 0 1.0);
        layers      3;
        spacing     $dx;            // substitution from the outer scope
    }
    beach
    {
        type        polygon;
        points      ((8 0) (12 0.8) (12 0) (8 0));
        spacing     $:dx;
    }
}

// ************************************************************************* //
EOF
} > "$tmpDir/case/system/blockParticlesDict"

{ header waveProperties constant; cat <<'EOF'
common
{
    depth       0.6;
    gravity     9.81;
}

wavemaker
{
    $common;
    theory      stokesSecond;
    height      0.05;
    period      1.5;
    direction   (1 0 0);
    rampTime    2;
}

absorption
{
    #include    "absorptionDict"
    depth       $..common.depth;    // OpenFOAM does not search outwards for a dotted name
}

// ************************************************************************* //
EOF
} > "$tmpDir/case/constant/waveProperties"

{ header absorptionDict constant; cat <<'EOF'
type            relaxationZone;
length          2.5;
weights         (0 0.25 0.5 0.75 1);
EOF
} > "$tmpDir/case/constant/absorptionDict"

# As Dictionary::writeFile() writes it (shortest round-trip doubles, long lists of
# points one per line, sub-dictionaries with 4-space indent).
{ header writtenDict system; cat <<'EOF'
tenth           0.1;
micro           1e-06;
third           0.3333333333333333;
negZero         -0;
huge            1e+300;
twoPointO       2.0;
scheme          wendlandC2;
title           "tank \"A\" run";
gravity         (0 -9.81 0);
points
(
    (0 1 0)
    (0.1 0.5 -1)
    (0.2 0.3333333333333333 -2)
    (0.30000000000000004 0.25 -3)
    (0.4 0.2 -4)
    (0.5 0.16666666666666666 -5)
);
regions
{
    box
    {
        min             (0 0 0);
    }
    empty           ();
}
a.b             2;

// ************************************************************************* //
EOF
} > "$tmpDir/case/system/writtenDict"

# The harness must be able to fail: OpenFOAM has to reject this one.
printf 'FoamFile { version 2.0; format ascii; class dictionary; object broken; }\na 1;\nsub\n{\n    b 2;\n' \
    > "$tmpDir/broken"
if checkFile "$tmpDir/broken" >/dev/null; then
    echo "foamDictionary accepted a dictionary with a missing '}': the check itself is broken"
    exit 1
fi

files=()
for top in tutorials etc; do
    [ -d "$srcDir/$top" ] || continue
    while IFS= read -r -d '' f; do
        startsWithFoamFile "$f" && files+=("$f")
    done < <(grep -rlIZ FoamFile "$srcDir/$top" 2>/dev/null | sort -z)
done
shipped=${#files[@]}
files+=("$tmpDir/case/system/controlDict" "$tmpDir/case/system/blockParticlesDict"
        "$tmpDir/case/constant/waveProperties" "$tmpDir/case/system/writtenDict" "$@")

failed=()
for f in "${files[@]}"; do
    checkFile "$f" || failed+=("${f#"$srcDir"/}")
done

echo "foamDictionary read ${#files[@]} dictionaries ($shipped shipped, $((${#files[@]} - shipped)) samples/extra)"
if [ ${#failed[@]} -gt 0 ]; then
    echo "OpenFOAM's foamDictionary rejects ${#failed[@]} file(s):"
    printf '    %s\n' "${failed[@]}"
    exit 1
fi
exit 0
