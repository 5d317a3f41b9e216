#!/usr/bin/env bash
# Prints the longest functions in src/, longest first: lines, name, file:line.
#
# Usage: scripts/longest-functions.sh [--top N] [--over N] [--all] [DIR...]
#   --top N   print the N longest (default 20)
#   --over N  print every function longer than N lines and exit 1 if there is one
#             (DESIGN.md: no function in src/ is longer than 80 lines)
#   --all     print every function
#   DIR...    directories or files to scan (default: src of this checkout)
#
# Parser: Universal Ctags (Debian's universal-ctags, installed by
# scripts/install-deps.sh), which parses C and C++ and reports where each function
# ends, so comments, strings and braces inside macros do not fool it as a brace
# counter would. On the tree of issue 10 it gives the issue's numbers (158, 153
# and 145 lines) and agrees line for line with clang's AST (FunctionDecl ranges
# from -Xclang -ast-dump=json over compile_commands.json) for all 430 functions
# the two have in common. The two differ only where the preprocessor decides:
# ctags lists a function-defining macro call (image_loader.c's API_FUNCTIONS) as
# one function where clang sees the functions it expands to, and lists both
# branches of an #if (ddouble.h's split and two-product) where clang sees one.
#
# A function's length is its lines from the line of its name to its closing brace.
#
# Data tables are exempt: a table is an array defined inside the function with
# `static const` storage and an initialiser (`static const char *const names[] =
# {...};`). Its lines are data, not control flow, so they are subtracted from the
# function's length; the last column shows how many were subtracted. File-scope
# tables (the loader's field tables) are not functions and are never listed.
set -euo pipefail

top=20
over=""
all=0
dirs=()
while [ $# -gt 0 ]; do
  case "$1" in
    --top) top="${2:?--top needs a number}"; shift 2 ;;
    --over) over="${2:?--over needs a number}"; shift 2 ;;
    --all) all=1; shift ;;
    -h|--help) sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "longest-functions: unknown option $1 (see --help)" >&2; exit 2 ;;
    *) dirs+=("$1"); shift ;;
  esac
done
case "$top$over" in *[!0-9]*) echo "longest-functions: --top and --over take whole numbers" >&2; exit 2 ;; esac

root="$(cd "$(dirname "$0")/.." && pwd)"
if [ ${#dirs[@]} -eq 0 ]; then
  cd "$root"
  dirs=(src)
fi
if ! ctags --version 2>/dev/null | grep -q "Universal Ctags"; then
  echo "longest-functions: needs Universal Ctags (apt-get install universal-ctags;" \
       "scripts/install-deps.sh installs it)" >&2
  exit 2
fi

# One record per function (f) and local variable (l): kind|file|line|end|scope|pattern.
# The pattern is the first line of the definition, enough to see `static const ...[]`.
tags="$(ctags -x --_xformat='%K|%F|%n|%{end}|%{scope}|%N|%P' \
          --languages=C,C++ --kinds-C=fl --kinds-C++=fl -R "${dirs[@]}")"

# Sum each function's table lines, then print: lines name file:line [table lines].
rows="$(printf '%s\n' "$tags" | awk -F'|' '
  $1 == "local" && $7 ~ /static[ \t]+const[^=]*\[[^]]*\][ \t]*=/ && $4 > $3 {
    table[$2 "|" $5] += $4 - $3 + 1
  }
  $1 == "function" { fn[++n] = $0 }
  END {
    for (i = 1; i <= n; i++) {
      split(fn[i], f, "|")
      t = table[f[2] "|" f[6]] + 0
      len = f[4] - f[3] + 1 - t
      printf "%d\t%s\t%s:%d\t%s\n", len, f[6], f[2], f[3], t ? "(" t " table lines not counted)" : ""
    }
  }' | sort -t$'\t' -k1,1nr -k3,3)"

# Aligned columns without column(1), which a minimal Debian lacks.
fmt() { awk -F'\t' '{ printf "%5d  %-32s %-36s %s\n", $1, $2, $3, $4 }' | sed 's/ *$//'; }

if [ -n "$over" ]; then
  long="$(printf '%s\n' "$rows" | awk -F'\t' -v max="$over" '$1 > max')"
  if [ -n "$long" ]; then
    printf '%s\n' "$long" | fmt
    echo "longest-functions: $(printf '%s\n' "$long" | wc -l) function(s) longer than $over lines" >&2
    exit 1
  fi
  echo "longest-functions: no function longer than $over lines"
  exit 0
fi
if [ "$all" -eq 1 ]; then
  printf '%s\n' "$rows" | fmt
else
  printf '%s\n' "$rows" | head -n "$top" | fmt
fi
