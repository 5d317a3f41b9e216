#!/usr/bin/env bash
# glint report in a real browser: headless Chromium loads index.html from disk;
# the page's own script checks that every <img> loaded (complete, naturalWidth >
# 0) and every table has rows, and writes the verdict into <div id="selfcheck">,
# which --dump-dom shows. A copy of the report with one image removed must make
# the same check fail, so the check itself is tested. A screenshot is kept in
# $GLINT_REPORT_SCREENSHOT when that is set.
set -u
G="${GLINT_EXE:?GLINT_EXE not set}"
ROOT="${GLINT_SOURCE_ROOT:?GLINT_SOURCE_ROOT not set}"
BUILD="${GLINT_BUILD_DIR:?GLINT_BUILD_DIR not set}"
CHROMIUM="${GLINT_CHROMIUM:-/usr/bin/chromium}"
if [[ ! -x "$CHROMIUM" ]]; then
  echo "SKIP: $CHROMIUM not found (apt-get install -y chromium)"
  exit 77
fi
T="$(mktemp -d)"
trap 'rm -rf "$T"' EXIT
fail=0
# Virtual time the page may use before the DOM is dumped: the page is local, so
# this only bounds a page that never finishes loading.
BUDGET_MS=10000

browser() { # out-dir-for-profile url extra-args...
  local profile; profile="$(mktemp -d "$T/profile.XXXX")"
  local url="$1"; shift
  timeout 120 "$CHROMIUM" --headless --no-sandbox --disable-gpu --disable-background-networking \
    --disable-component-update --disable-sync --no-first-run --user-data-dir="$profile" \
    --virtual-time-budget=$BUDGET_MS "$@" "$url" 2>"$T/chromium.err"
}

mkdir -p "$T/scenes" "$T/vdir"
cp "$ROOT/scenes/course-spheres.yaml" "$ROOT/scenes/schlick-variants.yaml" "$T/scenes/"
ln -s "$BUILD/validation_critical" "$T/vdir/validation_critical"
"$G" report --scenes "$T/scenes" --out "$T/rep" --width 96 --height 72 --validation-dir "$T/vdir" \
  >"$T/out" 2>"$T/err"
rc=$?
if [[ $rc -ne 0 && $rc -ne 1 ]]; then echo "FAIL: glint report exited $rc"; cat "$T/out" "$T/err"; exit 1; fi

check_dom() { # report-dir expected-ok label
  browser "file://$1/index.html" --dump-dom >"$T/dom.html"
  local line; line="$(grep -o '<div id="selfcheck"[^>]*>[^<]*' "$T/dom.html")"
  if [[ -z "$line" ]]; then echo "FAIL: $3: no self-check element in the DOM"; head -c 2000 "$T/chromium.err"; fail=1; return; fi
  echo "$3: $line"
  if ! grep -q "data-ok=\"$2\"" <<<"$line"; then echo "FAIL: $3: expected data-ok=\"$2\""; fail=1; fi
  SELF="$line"
}

SELF=""
check_dom "$T/rep" true "report"
# every image of the page: 4 per scene and 5 curves
n_img="$(grep -o 'data-images="[0-9]*"' <<<"$SELF" | grep -o '[0-9]*')"
[[ "$n_img" == "13" ]] || { echo "FAIL: $n_img images in the page, expected 13"; fail=1; }
n_tab="$(grep -o 'data-tables="[0-9]*"' <<<"$SELF" | grep -o '[0-9]*')"
[[ "${n_tab:-0}" -ge 8 ]] || { echo "FAIL: only ${n_tab:-0} tables"; fail=1; }

# the check must be able to fail: remove one image from a copy
cp -r "$T/rep" "$T/broken"
rm "$T/broken/scenes/course-spheres/heatmap.png"
check_dom "$T/broken" false "report with a missing image"
grep -q 'data-bad-images="scenes/course-spheres/heatmap.png"' <<<"$SELF" ||
  { echo "FAIL: the missing image is not named"; fail=1; }

# a screenshot of the real page (kept when asked for)
browser "file://$T/rep/index.html" --window-size=1400,3000 --screenshot="$T/shot.png" >/dev/null
if [[ ! -s "$T/shot.png" ]]; then echo "FAIL: no screenshot"; fail=1; fi
if [[ -n "${GLINT_REPORT_SCREENSHOT:-}" ]]; then cp "$T/shot.png" "$GLINT_REPORT_SCREENSHOT"; fi
exit $fail
