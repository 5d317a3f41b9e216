#!/usr/bin/env bash
# Hashes of the decoded pixels of every golden case (tests/golden/cases.txt):
# renders each case to EXR (scene-linear float) and PNG (display 8-bit) with the
# given glint and prints "id exr-sha1 png-sha1", the SHA-1 of the pixel data as
# OpenImageIO's iinfo --hash computes it (pixels only: EXR metadata such as the
# render time does not enter it).
#   scripts/pixel-hashes.sh GLINT                 print the hashes
#   scripts/pixel-hashes.sh GLINT --check FILE    compare with FILE; exit 1 on a difference
# Run from any directory; scene paths are relative to the source root.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
glint="$1"
shift
check=""
if [ "${1:-}" = "--check" ]; then check="$2"; fi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

trim() { sed -e 's/^[[:space:]]*//' -e 's/[[:space:]]*$//' <<<"$1"; }

hash_of() { # the SHA-1 line of iinfo --hash, or "missing"
  iinfo --hash "$1" 2>/dev/null | sed -n 's/^ *SHA-1: *//p' | head -n 1 | grep . || echo missing
}

while IFS='|' read -r id scene extra; do
  case "$id" in ''|'#'*) continue ;; esac
  id="$(trim "$id")"
  scene="$(trim "$scene")"
  # shellcheck disable=SC2086
  if ! "$glint" render "$root/$scene" $extra -o "$tmp/$id.exr" -o "$tmp/$id.png" --quiet \
       >"$tmp/$id.log" 2>&1; then
    echo "$id render-failed render-failed"
    sed 's/^/  /' "$tmp/$id.log" >&2
    continue
  fi
  echo "$id $(hash_of "$tmp/$id.exr") $(hash_of "$tmp/$id.png")"
done < "$root/tests/golden/cases.txt" > "$tmp/hashes.txt"

if [ -z "$check" ]; then
  cat "$tmp/hashes.txt"
  exit 0
fi
# every scene the repository ships is a golden case (cases.txt says so): a new
# scene without a case would go unguarded
missing=0
for f in "$root"/scenes/*.yaml "$root"/scenes/hard/*.yaml; do
  rel="${f#"$root"/}"
  if ! grep -Eq "\|[[:space:]]*$rel[[:space:]]*\|" "$root/tests/golden/cases.txt"; then
    echo "pixel-hashes: $rel has no case in tests/golden/cases.txt" >&2
    missing=1
  fi
done
if diff -u "$check" "$tmp/hashes.txt" && [ "$missing" -eq 0 ]; then
  echo "pixel-hashes: all $(wc -l < "$tmp/hashes.txt") cases match $check"
else
  [ "$missing" -eq 0 ] &&
    echo "pixel-hashes: decoded pixels differ from $check (lines above: - recorded, + now)" >&2
  exit 1
fi
