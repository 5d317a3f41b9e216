#!/usr/bin/env bash
# The layering of docs/architecture.md, checked on every #include "..." line of
# src/ and include/glint/: an edge from a module to one that is not below it fails.
#
#   util <- optics <- geom <- scene <- render <- (image, gpu, povray) <- (study, report) <- cli
#
# Modules in parentheses are peers, on one level: a peer may include a peer (the
# report runs the cost study), but module edges never form a cycle (checked
# with tsort over every edge between two modules). include/glint/
# holds the public headers; each belongs to the module whose API it is (table
# below), and a public header includes only public headers (an installed program
# has no src/). An include without a directory ("checker.h") is a file of the
# same module. Usage: check_layering.sh [SOURCE_ROOT]  (default: this checkout)
set -euo pipefail
root="${1:-${GLINT_SOURCE_ROOT:-$(cd "$(dirname "$0")/../.." && pwd)}}"
cd "$root"

# level of each module: higher may include lower; equal levels are peers
declare -A level=(
  [util]=0 [optics]=1 [geom]=2 [scene]=3 [render]=4
  [image]=5 [gpu]=5 [povray]=5 [study]=6 [report]=6 [cli]=7
)
# the module each public header belongs to
declare -A public=(
  [glint/vec3.h]=util [glint/error.h]=util [glint/image.h]=util
  [glint/optics.h]=optics [glint/scene.h]=scene
  [glint/render.h]=render
  [glint/glint.h]=render
)

bad=0
edges=0
module_edges="$(mktemp)"
trap 'rm -f "$module_edges"' EXIT
report() { echo "$1"; bad=$((bad + 1)); }

# module_of TARGET: the module an include target belongs to ("" if none)
module_of() {
  local target="$1"
  case "$target" in
    glint/*) echo "${public[$target]:-?}" ;;
    */*) echo "${target%%/*}" ;;
    *) echo "" ;;
  esac
}

check_edge() { # file line from target
  local file="$1" line="$2" from="$3" target="$4" to
  to="$(module_of "$target")"
  [ -z "$to" ] && return 0
  edges=$((edges + 1))
  if [ "$to" = "?" ]; then
    report "$file:$line: $target is a public header without a module; add it to the table in tests/layering/check_layering.sh"
    return 0
  fi
  if [ -z "${level[$to]+x}" ]; then
    report "$file:$line: $target is in '$to', which is not a module of the layering"
    return 0
  fi
  [ "$to" = "$from" ] && return 0
  echo "$from $to $file:$line" >>"$module_edges"
  if [ "${level[$to]}" -gt "${level[$from]}" ]; then
    report "$file:$line: $from includes $target: $to is above $from"
  fi
}

# every module directory of src/ must be in the table
for dir in src/*/; do
  m="$(basename "$dir")"
  if [ -z "${level[$m]+x}" ]; then
    report "src/$m/: a module that is not in the layering (docs/architecture.md)"
  fi
done

while IFS= read -r -d '' file; do
  rel="${file#./}"
  case "$rel" in
    include/glint/*) from="$(module_of "${rel#include/}")" ;;
    src/*) from="${rel#src/}"; from="${from%%/*}" ;;
  esac
  while IFS=: read -r line target; do
    if [[ "$rel" == include/glint/* && "$target" != glint/* && "$target" == */* ]]; then
      report "$rel:$line: a public header includes the internal $target"
      continue
    fi
    check_edge "$rel" "$line" "$from" "$target"
  done < <(grep -n '^[[:space:]]*#[[:space:]]*include[[:space:]]*"' "$file" |
           sed -E 's/^([0-9]+):[[:space:]]*#[[:space:]]*include[[:space:]]*"([^"]+)".*/\1:\2/')
done < <(find ./src ./include -type f \( -name '*.c' -o -name '*.h' -o -name '*.cpp' \) -print0 2>/dev/null | sort -z)

# no cycle between modules (only peer edges could still make one)
if ! cut -d' ' -f1,2 "$module_edges" | sort -u | tsort >/dev/null 2>"$module_edges.tsort"; then
  report "modules include each other in a cycle: $(grep -v '^tsort: -: input contains a loop' "$module_edges.tsort" | sed 's/^tsort: //' | tr '\n' ' ')"
  # an include line for each edge of the loop (tsort lists its modules in order)
  grep -v 'input contains a loop' "$module_edges.tsort" | sed 's/^tsort: //' |
    awk 'NR > 1 { print prev, $1 } { prev = $1 }' | sort -u |
    while read -r a b; do grep -m 1 "^$a $b " "$module_edges" || true; done
fi
rm -f "$module_edges.tsort"

if [ "$bad" -gt 0 ]; then
  echo "layering: $bad edge(s) against the layering, of $edges include edges checked"
  exit 1
fi
echo "layering: $edges include edges between modules, none against the layering"
