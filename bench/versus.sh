# bench/versus.sh: the alternating comparison of bench/run.sh (sourced by it; uses
# its ROOT, RUNS, WORK, OUT, GLINT, GLINT_BASE, PEER, POVRAY, BASELINE, now, median).
#
# One config is a scene, a size, a depth and a thread count. Each of RUNS rounds runs
# every contender once, in a fixed order (baseline glint, current glint, peer-user,
# peer-builtin, POV-Ray), so that load changes during the bench hit all alike.
# versus_runs.csv keeps every run; versus.csv the medians, the ratios and the ray
# counts; raycheck.csv each side's counts against the current glint's.

# Largest relative difference of any ray count (primary, shadow, reflected,
# refracted, total) from the current glint's that the bench accepts: the issue's
# 0.01 %. A float peer may move a few grazing rays; a wrong model moves thousands.
RAY_COUNT_TOLERANCE=1e-4

VERSUS_FAILED=0

# A copy of scene $1 at $2 with opaque shadows (the speed figures use them: every
# object blocks light, the peer's only mode); the ray counts do not depend on it.
opaque_copy() {
  local src=$1 dst=$2
  if grep -Eq '^render:.*shadows:[[:space:]]*opaque' "$src"; then
    cp "$src" "$dst"
  elif grep -Eq '^render:[[:space:]]*\{' "$src"; then
    sed -E 's/^render:[[:space:]]*\{/render: {shadows: opaque, /' "$src" > "$dst"
  elif grep -Eq '^render:[[:space:]]*$' "$src"; then
    sed -E 's/^render:[[:space:]]*$/render:\n  shadows: opaque/' "$src" > "$dst"
  else
    { cat "$src"; echo "render: {shadows: opaque}"; } > "$dst"
  fi
  # a scene that already says "shadows: filtered" makes the loader refuse the copy
  # (a duplicate key): that stops the bench here instead of timing the wrong thing
  "$GLINT" effects "$dst" >/dev/null
}

# glint --stats -> "trace primary shadow reflected refracted"
glint_counts() {
  awk '/Primary rays/ {p=$3} /Shadow rays/ {s=$3} /Reflected rays/ {r=$3}
       /Refracted rays/ {f=$3} /Trace time/ {t=$3} END {print t, p, s, r, f}'
}
# the peer's key=value line -> the same five fields
peer_counts() {
  tr ' ' '\n' | awk -F= '{v[$1]=$2} END {print v["trace_seconds"], v["primary"], v["shadow"], v["reflected"], v["refracted"]}'
}

# One run of one contender; appends a row to versus_runs.csv.
# args: program config round scene width height depth threads
versus_one() {
  local prog=$1 cfg=$2 i=$3 scene=$4 w=$5 h=$6 d=$7 t=$8 o="$WORK/$2-$1" t0 t1 f
  local size=(--width "$w" --height "$h" --depth "$d")
  t0=$(now)
  case $prog in
    baseline) f=$("$GLINT_BASE" render "$scene" -o "$o.exr" -o "$o.png" "${size[@]}" --threads "$t" --stats --quiet | glint_counts) ;;
    current) f=$("$GLINT" render "$scene" -o "$o.exr" -o "$o.png" "${size[@]}" --threads "$t" --stats --quiet | glint_counts) ;;
    peer-user|peer-builtin)
      f=$("$PEER" "$scene" --variant "${prog#peer-}" "${size[@]}" --threads "$t" -o "$o.pfm" 2>/dev/null | peer_counts) ;;
    povray)
      f=$(cd "$WORK" && "$POVRAY" "+I$cfg.pov" "+O$o.png" "+W$w" "+H$h" -D -A +FN16 File_Gamma=1.0 \
            "+WT$t" 2>&1 >/dev/null | sed -n 's/.*Trace Time:.*(\([0-9.]*\) seconds).*/\1/p')
      f="$f - - - -" ;;
  esac
  t1=$(now)
  read -r trace p s r x <<< "$f"
  local rays=-
  [ "$p" != - ] && rays=$((p + s + r + x))
  echo "$cfg,$i,$prog,$(awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.6f", b - a}'),$trace,$p,$s,$r,$x,$rays" >> "$OUT/versus_runs.csv"
}

# Median of column $3 of contender $2 in config $1 (- when it has no figures).
versus_median() {
  local v
  v=$(awk -F, -v c="$1" -v p="$2" -v k="$3" '$1==c && $3==p && $k!="-" && $k!="" {print $k}' \
        "$OUT/versus_runs.csv")
  if [ -z "$v" ]; then echo -; else echo "$v" | median; fi
}
# x / y with 3 decimals, - if either is missing
ratio() { if [ "$1" = - ] || [ "$2" = - ]; then echo -; else awk -v a="$1" -v b="$2" 'BEGIN {printf "%.3f", a / b}'; fi; }

# Relative difference of count a from reference b (0 when both are 0).
rel_diff() { awk -v a="$1" -v b="$2" 'BEGIN {d = a - b; if (d < 0) d = -d; print (b == 0 ? (d > 0) : d / b)}'; }

# Checks every run's counts of every glint and peer contender against the current
# glint's first run; a difference above RAY_COUNT_TOLERANCE fails the bench.
versus_check() {
  local cfg=$1 ref prog line worst
  ref=$(awk -F, -v c="$cfg" '$1==c && $3=="current" {print $6, $7, $8, $9, $10; exit}' "$OUT/versus_runs.csv")
  awk -F, -v c="$cfg" '$1==c && $3!="povray" {print $3, $6, $7, $8, $9, $10}' "$OUT/versus_runs.csv" |
    while read -r prog a b c2 d e; do
      read -r ra rb rc rd re <<< "$ref"
      worst=$(for pair in "$a $ra" "$b $rb" "$c2 $rc" "$d $rd" "$e $re"; do rel_diff $pair; done | sort -g | tail -1)
      echo "$cfg,$prog,$a,$b,$c2,$d,$e,$worst"
    done | sort -u > "$WORK/check-$cfg.csv"
  cat "$WORK/check-$cfg.csv" >> "$OUT/raycheck.csv"
  while IFS=, read -r _ prog _ _ _ _ _ worst; do
    if awk -v w="$worst" -v tol="$RAY_COUNT_TOLERANCE" 'BEGIN {exit !(w > tol)}'; then
      echo "!!!! BENCH FAILED: $cfg: $prog's ray counts differ from the current glint's by $worst (relative) > $RAY_COUNT_TOLERANCE" >&2
      VERSUS_FAILED=1
    fi
  done < "$WORK/check-$cfg.csv"
}

# One config: every contender RUNS times, alternately; then the checks and medians.
# args: config scene width height depth threads with_povray(yes|no)
versus_config() {
  local cfg=$1 scene=$2 w=$3 h=$4 d=$5 t=$6 pov=$7 i prog progs="current peer-user peer-builtin"
  local wall trace rays mrays base_trace pov_wall worst
  if "$GLINT_BASE" effects "$scene" >/dev/null 2>&1; then
    progs="baseline $progs"
  else
    echo "note: glint $BASELINE cannot load $scene; it is left out of $cfg" >&2
  fi
  if [ "$pov" = yes ]; then
    "$GLINT" export-pov "$scene" -o "$WORK/$cfg.pov" --width "$w" --height "$h" --depth "$d" 2>/dev/null
    progs="$progs povray"
  fi
  echo "== $cfg ($(basename "$scene") ${w}x$h depth $d, $t threads): $progs; $RUNS alternating rounds" >&2
  for i in $(seq 1 "$RUNS"); do
    for prog in $progs; do versus_one "$prog" "$cfg" "$i" "$scene" "$w" "$h" "$d" "$t"; done
  done
  versus_check "$cfg"
  base_trace=$(versus_median "$cfg" baseline 5)
  pov_wall=$(versus_median "$cfg" povray 4)
  for prog in $progs; do
    wall=$(versus_median "$cfg" "$prog" 4)
    trace=$(versus_median "$cfg" "$prog" 5)
    rays=$(awk -F, -v c="$cfg" -v p="$prog" '$1==c && $3==p {print $10; exit}' "$OUT/versus_runs.csv")
    mrays=-
    [ "$rays" != - ] && mrays=$(awk -v r="$rays" -v t="$trace" 'BEGIN {printf "%.3f", 1e-6 * r / t}')
    worst=$(awk -F, -v c="$cfg" -v p="$prog" '$1==c && $2==p {print $8}' "$OUT/raycheck.csv" | sort -g | tail -1)
    echo "$cfg,$(basename "$scene"),$w,$h,$d,$t,$RUNS,$prog,$wall,$trace,$mrays,$rays,$(ratio "$base_trace" "$trace"),$(ratio "$wall" "$pov_wall"),${worst:--}" >> "$OUT/versus.csv"
  done
}

# The whole comparison: the course scene (opaque shadows) at the issue's sizes,
# then the sphere scenes (bench/scenes/spheres-1e4.yaml and -1e6.yaml, or the
# 300-sphere golden scene until they exist) at their own size and depth.
versus_all() {
  local course="$WORK/course-spheres-opaque.yaml" s name spheres=()
  echo "config,run,program,wall_seconds,trace_seconds,primary,shadow,reflected,refracted,rays" > "$OUT/versus_runs.csv"
  echo "config,scene,width,height,depth,threads,runs,program,wall_median,trace_median,mrays_per_s,rays,mrays_over_baseline,wall_over_povray,ray_count_rel_diff" > "$OUT/versus.csv"
  echo "config,program,primary,shadow,reflected,refracted,rays,worst_rel_diff_vs_current" > "$OUT/raycheck.csv"
  opaque_copy "$ROOT/scenes/course-spheres.yaml" "$course"
  versus_config course-1920-d10-t1 "$course" 1920 1440 10 1 yes
  versus_config course-1920-d10-t2 "$course" 1920 1440 10 2 yes
  versus_config course-800-d5-t2 "$course" 800 600 5 2 yes
  for s in "$ROOT/bench/scenes/spheres-1e4.yaml" "$ROOT/bench/scenes/spheres-1e6.yaml"; do
    [ -f "$s" ] && spheres+=("$s")
  done
  if [ ${#spheres[@]} -eq 0 ]; then
    echo "note: bench/scenes/spheres-1e4.yaml and -1e6.yaml are not there yet; using tests/golden/many-spheres.yaml at 1280x960" >&2
    opaque_copy "$ROOT/tests/golden/many-spheres.yaml" "$WORK/many-spheres.yaml"
    versus_config many-spheres-t1 "$WORK/many-spheres.yaml" 1280 960 4 1 no
    versus_config many-spheres-t2 "$WORK/many-spheres.yaml" 1280 960 4 2 no
  fi
  for s in "${spheres[@]}"; do
    name=$(basename "$s" .yaml)
    opaque_copy "$s" "$WORK/$name.yaml"
    local w h d
    read -r w h d <<< "$(scene_size "$WORK/$name.yaml")"
    versus_config "$name-t1" "$WORK/$name.yaml" "$w" "$h" "$d" 1 no
    versus_config "$name-t2" "$WORK/$name.yaml" "$w" "$h" "$d" 2 no
  done
}

# "width height depth" of a scene file as its own settings say (the peer's loader).
scene_size() { "$PEER" "$1" --info; }
