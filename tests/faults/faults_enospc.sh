#!/usr/bin/env bash
# A full disk. Three ways to make one:
#   - the LD_PRELOAD library tests/faults/enospc_shim.c (argument 1): writes to
#     the files matching a pattern fail with ENOSPC after N bytes, or close()
#     fails with ENOSPC; no mount rights needed;
#   - /dev/full for the commands that write to stdout;
#   - a small tmpfs in a mount namespace of the test's own (unshare -m), where
#     this machine lets the test mount one (else that case says why it skips).
# Expected every time: exit 4, a message naming the file and the reason, no
# truncated or temporary file, the previous output byte for byte as it was;
# the report marks the scene it could not write and writes the rest.
source "$(dirname "$0")/lib.sh"
SHIM="${1:?usage: faults_enospc.sh ENOSPC_SHIM.so}"
# Under AddressSanitizer the shim comes before the sanitizer's runtime in the
# library order; that is what the test wants (the shim forwards to it).
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}verify_asan_link_order=0"

# Bytes the shim lets through before the disk is "full": past the first write
# of a file (so the failure comes mid-file, not at its start) and far below the
# size of any output tested (a 64 x 48 EXR or PNG is > 4 KiB).
FULL_AFTER=1000
# The tmpfs: 64 KiB holds the earlier (tiny) output and not the new EXR.
TMPFS_SIZE=64k

scene="$TMP/s.yaml"
tiny_scene "$scene" 64 48

# full CMD...: runs CMD with the shim making files under $dir full
full() { env LD_PRELOAD="$SHIM" GLINT_ENOSPC_MATCH="$dir/*" GLINT_ENOSPC_AFTER=$FULL_AFTER "$@"; }

# --- render: EXR, PNG, and a close that fails (space reserved late)
for ext in exr png; do
  for mode in write close; do
    dir="$TMP/render-$ext-$mode"
    mkdir -p "$dir"
    echo "an earlier render" >"$dir/a.$ext"
    h=$(hash_of "$dir/a.$ext")
    if [ "$mode" = close ]; then
      expect_exit 4 full GLINT_ENOSPC_CLOSE=1 "$GLINT" render "$scene" -o "$dir/a.$ext" --quiet
    else
      expect_exit 4 full "$GLINT" render "$scene" -o "$dir/a.$ext" --quiet
    fi
    expect_err "a\.$ext.*No space left on device"
    expect_same "$dir/a.$ext" "$h" "render .$ext ($mode fails)"
    expect_no_leftovers "$dir" "render .$ext ($mode fails)"
  done
done
# the shim does make the failure: without it the same render writes the file
dir="$TMP/render-control"
mkdir -p "$dir"
expect_exit 0 "$GLINT" render "$scene" -o "$dir/a.exr" --quiet
[ "$(stat -c %s "$dir/a.exr")" -gt "$FULL_AFTER" ] && ok || fail "control: a.exr is not larger than $FULL_AFTER bytes"

# --- stdout on /dev/full
if [ -w /dev/full ]; then
  expect_exit 4 sh -c "\"$GLINT\" fresnel --n1 1 --n2 1.5 --theta-i-deg 45 >/dev/full"
  expect_err "stdout failed"
  expect_exit 4 sh -c "\"$GLINT\" curves fresnel --n1 1 --n2 1.5 --step-deg 0.01 >/dev/full"
  expect_err "stdout failed"
  expect_exit 4 sh -c "\"$GLINT\" export-pov \"$scene\" >/dev/full"
  expect_err "stdout failed"
else
  echo "SKIP: /dev/full is not writable here; its cases were not run"
fi

# --- report: one scene's directory is full; the other scene and the
# documents are written, and the full one is marked
if [ -n "$REAL_POVRAY" ] && command -v python3 >/dev/null; then
  mkdir -p "$TMP/scenes"
  tiny_scene "$TMP/scenes/a-good.yaml" 32 24
  tiny_scene "$TMP/scenes/b-full.yaml" 32 24
  rep="$TMP/rep"
  expect_exit 4 env LD_PRELOAD="$SHIM" GLINT_ENOSPC_MATCH="*/scenes/b-full/*" GLINT_ENOSPC_AFTER=0 \
    "$GLINT" report --scenes "$TMP/scenes" --out "$rep" --no-validation
  python3 - "$rep/summary.json" <<'PY' && ok || fail "report, one scene full: summary.json"
import json, sys
s = {x["scene"]: x for x in json.load(open(sys.argv[1]))["scenes"]}
a, b = s["a-good"], s["b-full"]
bad = []
if a["status"] != "ok": bad.append("a-good: %s" % a.get("error"))
if b["status"] != "error" or "No space left on device" not in b.get("error", ""):
    bad.append("b-full not marked: %s" % b)
if bad: print("FAIL:", "; ".join(bad)); sys.exit(1)
PY
  grep -q "No space left on device" "$rep/index.html" && ok || fail "report: index.html does not mark the full scene"
  expect_no_leftovers "$rep" "report, one scene full"

  # the whole output directory full: the report fails (4) and the one before
  # it stays as it was
  h_idx=$(hash_of "$rep/index.html") h_json=$(hash_of "$rep/summary.json")
  dir="$rep"
  expect_exit 4 full "$GLINT" report --scenes "$TMP/scenes" --out "$rep" --no-validation
  expect_err "No space left on device"
  expect_same "$rep/index.html" "$h_idx" "report, directory full"
  expect_same "$rep/summary.json" "$h_json" "report, directory full"
  expect_no_leftovers "$rep" "report, directory full"
else
  echo "SKIP: the report cases need povray (3.7) and python3"
fi

# --- a real full file system: a small tmpfs in a private mount namespace
mnt="$TMP/mnt"
mkdir -p "$mnt"
tiny_scene "$TMP/big.yaml" 256 192 # its EXR is larger than the tmpfs
if unshare -m sh -c "mount -t tmpfs -o size=$TMPFS_SIZE glint-faults '$mnt'" 2>/dev/null; then
  unshare -m sh -c '
    mount -t tmpfs -o size='"$TMPFS_SIZE"' glint-faults "$1" || exit 90
    echo "an earlier render" >"$1/a.exr"
    before=$(sha256sum <"$1/a.exr")
    "$2" render "$3" -o "$1/a.exr" --quiet 2>"$4/tmpfs.err"
    rc=$?
    [ "$(sha256sum <"$1/a.exr")" = "$before" ] || exit 91
    [ "$(ls -A "$1")" = "a.exr" ] || exit 92
    exit $rc' sh "$mnt" "$GLINT" "$TMP/big.yaml" "$TMP" &>/dev/null
  rc=$?
  case $rc in
    4) grep -q "No space left on device" "$TMP/tmpfs.err" && ok || fail "tmpfs: $(cat "$TMP/tmpfs.err")" ;;
    91) fail "tmpfs: the earlier a.exr was changed" ;;
    92) fail "tmpfs: glint left files behind on the full file system" ;;
    *) fail "tmpfs: exit $rc, want 4: $(cat "$TMP/tmpfs.err" 2>/dev/null)" ;;
  esac
else
  echo "SKIP: mounting a tmpfs is not allowed here (unshare -m + mount -t tmpfs failed); the real full file system case was not run"
fi
finish
