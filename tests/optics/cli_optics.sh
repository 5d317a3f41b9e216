#!/usr/bin/env bash
# glint fresnel / glint curves: header, a known row, TIR emptiness, files, exit codes.
set -u
G=${GLINT_EXE:?GLINT_EXE must point at the glint executable}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
expect_rc() { # expected command...
    local want=$1; shift
    "$@" >"$T/out" 2>"$T/err"; local rc=$?
    [ "$rc" = "$want" ] || fail "'$*' exited $rc, expected $want ($(head -c 300 "$T/err"))"
}
expect_msg() { # text: the last command's stderr must name it
    grep -q -- "$1" "$T/err" || fail "message does not name '$1': $(cat "$T/err")"
}

FRESNEL_HEADER='n1,n2,theta_i_deg,cos_i,theta_t_deg,cos_t,tir,rs,rp,r,t,schlick,schlick2'
SNELL_HEADER='n1,n2,theta_i_deg,theta_t_deg,tir,critical_deg'
BEER_HEADER='distance,t_r,t_g,t_b'

# --- glint fresnel: header and the normal-incidence row, air -> glass R = 0.04
expect_rc 0 "$G" fresnel --n1 1 --n2 1.5 --theta-i-deg 0
[ "$(sed -n 1p "$T/out")" = "$FRESNEL_HEADER" ] || fail "fresnel header: $(sed -n 1p "$T/out")"
[ "$(wc -l <"$T/out")" = 2 ] || fail "fresnel prints one row after the header"
awk -F, 'NR == 2 {
    # R = ((1 - 1.5) / 2.5)^2 = 0.04, T = 0.96, theta_t = 0, cos_t = 1, no TIR
    ok = ($7 == 0) && ($10 > 0.04 - 1e-15) && ($10 < 0.04 + 1e-15) &&
         ($11 > 0.96 - 1e-15) && ($11 < 0.96 + 1e-15) && ($5 == 0) && ($6 == 1) &&
         ($8 == $9) && (NF == 13)
    exit ok ? 0 : 1 }' "$T/out" || fail "normal incidence row: $(sed -n 2p "$T/out")"
# the same through --cos-i
expect_rc 0 "$G" fresnel --n1 1 --n2 1.5 --cos-i 1
awk -F, 'NR == 2 { exit ($10 > 0.04 - 1e-15 && $10 < 0.04 + 1e-15) ? 0 : 1 }' "$T/out" ||
    fail "--cos-i 1 row: $(sed -n 2p "$T/out")"
# numbers round-trip: 17 significant digits
grep -q '0.95999999999999996' "$T/out" || fail "T is not printed with %.17g: $(sed -n 2p "$T/out")"

# --- TIR: glass -> air at 60 degrees, theta_t and cos_t empty, R = 1, T = 0
expect_rc 0 "$G" fresnel --n1 1.5 --n2 1 --theta-i-deg 60
awk -F, 'NR == 2 { exit ($5 == "" && $6 == "" && $7 == 1 && $10 == 1 && $11 == 0 && $13 == 1 && NF == 13) ? 0 : 1 }' \
    "$T/out" || fail "TIR row: $(sed -n 2p "$T/out")"
# just inside the critical angle it transmits (HARD_CASES H2)
expect_rc 0 "$G" fresnel --n1 1.5 --n2 1 --cos-i 0.74535599249993
awk -F, 'NR == 2 { exit ($7 == 0 && $6 > 1.9e-8 && $6 < 1.95e-8) ? 0 : 1 }' "$T/out" ||
    fail "critical + 1 ulp row: $(sed -n 2p "$T/out")"
# exactly critical (H1) is TIR
expect_rc 0 "$G" fresnel --n1 1.5 --n2 1 --cos-i 0.7453559924999299
awk -F, 'NR == 2 { exit ($7 == 1 && $6 == "") ? 0 : 1 }' "$T/out" || fail "H1 row: $(sed -n 2p "$T/out")"

# --- glint fresnel usage and invalid values
expect_rc 0 "$G" fresnel --help
grep -q 'usage: glint fresnel' "$T/out" || fail "fresnel --help"
expect_rc 2 "$G" fresnel --n2 1.5 --theta-i-deg 10;            expect_msg --n1
expect_rc 2 "$G" fresnel --n1 1 --theta-i-deg 10;              expect_msg --n2
expect_rc 2 "$G" fresnel --n1 1 --n2 1.5;                      expect_msg --theta-i-deg
expect_rc 2 "$G" fresnel --n1 1 --n2 1.5 --cos-i 1 --theta-i-deg 0; expect_msg --cos-i
expect_rc 2 "$G" fresnel --n1 abc --n2 1.5 --cos-i 1;          expect_msg --n1
expect_rc 2 "$G" fresnel --n1 1 --n2 1.5 --cos-i;              expect_msg --cos-i
expect_rc 2 "$G" fresnel --n1 1 --n2 1.5 --cos-i 1 --bogus;    expect_msg --bogus
expect_rc 3 "$G" fresnel --n1 0 --n2 1.5 --cos-i 1;            expect_msg --n1
expect_rc 3 "$G" fresnel --n1 1 --n2 -2 --cos-i 1;             expect_msg --n2
expect_rc 3 "$G" fresnel --n1 nan --n2 1.5 --cos-i 1;          expect_msg --n1
expect_rc 3 "$G" fresnel --n1 1 --n2 1.5 --cos-i 1.5;          expect_msg --cos-i
expect_rc 3 "$G" fresnel --n1 1 --n2 1.5 --theta-i-deg 91;     expect_msg --theta-i-deg
expect_rc 3 "$G" fresnel --n1 1 --n2 1.5 --theta-i-deg nan;    expect_msg --theta-i-deg

# --- glint curves fresnel: file written, header, 0..90 inclusive
expect_rc 0 "$G" curves fresnel --n1 1 --n2 1.5 --step-deg 1 -o "$T/f.csv"
[ "$(sed -n 1p "$T/f.csv")" = "$FRESNEL_HEADER" ] || fail "curves fresnel header"
[ "$(wc -l <"$T/f.csv")" = 92 ] || fail "curves fresnel: 91 rows expected, got $(($(wc -l <"$T/f.csv") - 1))"
awk -F, 'NR == 2 { exit ($3 == 0 && $10 > 0.04 - 1e-15 && $10 < 0.04 + 1e-15) ? 0 : 1 }' "$T/f.csv" ||
    fail "curves fresnel first row: $(sed -n 2p "$T/f.csv")"
awk -F, 'END { exit ($3 == 90 && $4 == 0 && $10 == 1) ? 0 : 1 }' "$T/f.csv" ||
    fail "curves fresnel last row: $(tail -n 1 "$T/f.csv")"
[ -z "$(ls -A "$T" | grep tmp-)" ] || fail "temporary files left behind: $(ls -A "$T")"
# to stdout without -o; every TIR row has empty theta_t and cos_t
expect_rc 0 "$G" curves fresnel --n1 1.5 --n2 1 --step-deg 0.5
awk -F, 'NR > 1 && $7 == 1 && ($5 != "" || $6 != "" || $10 != 1 || $11 != 0) { bad = 1 }
         NR > 1 && $7 == 0 && ($5 == "" || $6 == "") { bad = 1 }
         NR > 1 && $7 == 1 { tir++ }
         END { exit (!bad && tir > 0) ? 0 : 1 }' "$T/out" || fail "TIR rows of curves fresnel"
# the first TIR angle is past the critical angle (41.81 degrees)
awk -F, 'NR > 1 && $7 == 1 { print $3; exit }' "$T/out" | grep -qx '42' ||
    fail "first TIR row of glass->air at 0.5 degree steps should be 42"

# --- glint curves snell
expect_rc 0 "$G" curves snell --n1 1.5 --n2 1 --step-deg 10 -o "$T/s.csv"
[ "$(sed -n 1p "$T/s.csv")" = "$SNELL_HEADER" ] || fail "curves snell header"
awk -F, 'NR > 1 && $5 == 1 && $4 != "" { bad = 1 } NR > 1 && ($6 < 41.81 || $6 > 41.82) { bad = 1 }
         END { exit bad ? 1 : 0 }' "$T/s.csv" || fail "snell rows: $(cat "$T/s.csv")"
expect_rc 0 "$G" curves snell --n1 1 --n2 1.5 --step-deg 30
awk -F, 'NR > 1 && $6 != "" { bad = 1 } END { exit bad ? 1 : 0 }' "$T/out" ||
    fail "critical_deg must be empty when n1 <= n2: $(cat "$T/out")"

# --- glint curves beer
expect_rc 0 "$G" curves beer --absorption 1,0,0.5 --max-distance 2 --steps 4 -o "$T/b.csv"
[ "$(sed -n 1p "$T/b.csv")" = "$BEER_HEADER" ] || fail "curves beer header"
[ "$(wc -l <"$T/b.csv")" = 6 ] || fail "curves beer: 5 rows expected"
awk -F, 'NR == 2 { ok = ($1 == 0 && $2 == 1 && $3 == 1 && $4 == 1) }
         NR == 6 { e = exp(-2); ok = ok && ($1 == 2) && ($2 > e - 1e-15) && ($2 < e + 1e-15) && ($3 == 1) }
         END { exit ok ? 0 : 1 }' "$T/b.csv" || fail "beer rows: $(cat "$T/b.csv")"
expect_rc 2 "$G" curves beer --absorption 1,2 --max-distance 2;   expect_msg --absorption
expect_rc 2 "$G" curves beer --max-distance 2;                    expect_msg --absorption
expect_rc 2 "$G" curves beer --absorption 1,2,3;                  expect_msg --max-distance
expect_rc 3 "$G" curves beer --absorption 1,-2,3 --max-distance 2; expect_msg --absorption
expect_rc 3 "$G" curves beer --absorption 1,2,3 --max-distance 0; expect_msg --max-distance
expect_rc 3 "$G" curves beer --absorption 1,2,3 --max-distance 2 --steps 0; expect_msg --steps

# --- glint curves usage, values, I/O
expect_rc 0 "$G" curves --help
grep -q 'glint curves beer' "$T/out" || fail "curves --help"
expect_rc 0 "$G" curves fresnel --help
expect_rc 2 "$G" curves
expect_rc 2 "$G" curves rainbow --n1 1 --n2 1.5;                 expect_msg rainbow
expect_rc 2 "$G" curves fresnel --n2 1.5;                        expect_msg --n1
expect_rc 2 "$G" curves fresnel --n1 1 --n2 1.5 --step-deg x;    expect_msg --step-deg
expect_rc 2 "$G" curves fresnel --n1 1 --n2 1.5 --wat 3;         expect_msg --wat
expect_rc 3 "$G" curves fresnel --n1 1 --n2 1.5 --step-deg 0;    expect_msg --step-deg
expect_rc 3 "$G" curves snell --n1 inf --n2 1.5;                 expect_msg --n1
expect_rc 4 "$G" curves fresnel --n1 1 --n2 1.5 -o "$T/no/such/dir/f.csv"
expect_rc 4 "$G" curves fresnel --n1 1 --n2 1.5 -o "$T"

# --- --plot with gnuplot: an SVG appears, atomically, with the curves' titles
if command -v gnuplot >/dev/null 2>&1; then
    expect_rc 0 "$G" curves fresnel --n1 1.5 --n2 1 --step-deg 1 -o "$T/p.csv" --plot "$T/p.svg"
    grep -q '<svg' "$T/p.svg" 2>/dev/null || fail "fresnel --plot wrote no SVG"
    grep -q 'Schlick2' "$T/p.svg" 2>/dev/null || fail "fresnel plot lacks the Schlick2 curve"
    grep -q 'critical angle' "$T/p.svg" 2>/dev/null || fail "fresnel plot lacks the critical-angle mark"
    expect_rc 0 "$G" curves snell --n1 1.5 --n2 1 --plot "$T/s.svg"
    grep -q '<svg' "$T/s.svg" 2>/dev/null || fail "snell --plot wrote no SVG"
    expect_rc 0 "$G" curves beer --absorption 1,0.5,0.1 --max-distance 3 --plot "$T/b.svg"
    grep -q '<svg' "$T/b.svg" 2>/dev/null || fail "beer --plot wrote no SVG"
    expect_rc 4 "$G" curves fresnel --n1 1 --n2 1.5 --plot "$T/no/dir/p.svg"
    [ -z "$(ls -A "$T" | grep tmp-)" ] || fail "temporary plot files left behind: $(ls -A "$T")"
else
    echo "gnuplot not installed: --plot not checked"
fi

if [ "$fails" -gt 0 ]; then
    echo "$fails check(s) failed"
    exit 1
fi
echo "all optics CLI checks passed"
