#!/usr/bin/env python3
"""glint mutation testing: lists the mutants of C files and applies one.

  mutants.py list FILE...        one mutant a line: FILE<TAB>LINE<TAB>OPERATOR<TAB>COLUMN<TAB>FROM<TAB>TO
  mutants.py apply SRC DST LINE COLUMN FROM TO   writes SRC with that one change as DST

Operators (the usual ones):
  relational   <  <=  >  >=  ==  !=  swapped for their neighbour (< for <=, == for !=)
  arithmetic   binary + and - swapped
  constant     an integer literal off by one (n+1), a floating literal off by one
               ulp (the next double up) and off by one (x+1)
  remove       a statement line (an assignment or a call) replaced by ';'
  swap         the two arguments of a two-argument call exchanged
Lines that are comments, preprocessor directives or hold string literals are left
alone (a mutant there tests the compiler, not the tests), and so are the
declarations' initialisers of constant tables.
"""
import math
import re
import sys

REL = {"<": "<=", "<=": "<", ">": ">=", ">=": ">", "==": "!=", "!=": "=="}
REL_RE = re.compile(r"(?<![<>=!\-])(<=|>=|==|!=|<|>)(?![<>=])")
ARITH_RE = re.compile(r"(?<=[\w\)\]]) ([+-]) (?=[\w\(])")
INT_RE = re.compile(r"(?<![\w.])(\d+)(?![\w.])")
FLOAT_RE = re.compile(r"(?<![\w.])(\d+\.\d*(?:[eE][+-]?\d+)?|\d+[eE][+-]?\d+)(?![\w.])")
STMT_RE = re.compile(r"^\s+(?:[A-Za-z_][\w.\->\[\]]*\s*(?:=|\+=|-=|\*=|/=)[^=].*|[A-Za-z_]\w*\(.*\));\s*$")
CALL2_RE = re.compile(r"\b([A-Za-z_]\w*)\(([^(),]+), ([^(),]+)\)")
DECL_RE = re.compile(r"^\s*(?:static\s+)?(?:const\s+)?(?:struct\s+\w+|unsigned|int|double|float|size_t|char|long|uint\w+|glint_\w+)\b[\w\s\*]*\s\**\w+(\[\w*\])?\s*=")
KEYWORDS = {"if", "while", "for", "switch", "return", "sizeof"}
# a parameter declaration ("double eta", "const struct glint_ray *r"): a
# definition's parameter list, not a call's arguments
PARAM_RE = re.compile(r"^(?:const\s+)?(?:struct\s+)?\w+\s+\**\s*\w+$")


def code_lines(text):
    """(line number, line) of the lines that are code, outside block comments."""
    in_comment = False
    for n, line in enumerate(text.split("\n"), 1):
        s = line.strip()
        if in_comment:
            if "*/" in s:
                in_comment = False
            continue
        if s.startswith("/*"):
            in_comment = "*/" not in s
            continue
        if not s or s.startswith(("#", "*", "//")) or '"' in s or "'" in s:
            continue
        # a trailing comment is not code
        line = re.sub(r"/\*.*?\*/", lambda m: " " * len(m.group(0)), line)
        line = line.split("//")[0]
        yield n, line


def next_up(text):
    v = float(text)
    return repr(math.nextafter(v, math.inf))


def mutants_of(path):
    with open(path) as f:
        text = f.read()
    for n, line in code_lines(text):
        for m in REL_RE.finditer(line):
            yield n, "relational", m.start(), m.group(1), REL[m.group(1)]
        for m in ARITH_RE.finditer(line):
            op = m.group(1)
            yield n, "arithmetic", m.start(1), op, "-" if op == "+" else "+"
        for m in FLOAT_RE.finditer(line):
            lit = m.group(1)
            yield n, "constant-ulp", m.start(1), lit, next_up(lit)
            yield n, "constant-one", m.start(1), lit, repr(float(lit) + 1.0)
        floats = [(m.start(1), m.end(1)) for m in FLOAT_RE.finditer(line)]
        for m in INT_RE.finditer(line):
            if any(a <= m.start(1) < b for a, b in floats):
                continue
            yield n, "constant-one", m.start(1), m.group(1), str(int(m.group(1)) + 1)
        if STMT_RE.match(line) and not DECL_RE.match(line) and \
                line.split("(")[0].strip() not in KEYWORDS:
            body = line.strip()
            yield n, "remove", line.index(body), body, ";"
        for m in CALL2_RE.finditer(line):
            if m.group(1) in KEYWORDS:
                continue
            a, b = m.group(2).strip(), m.group(3).strip()
            if a != b and not PARAM_RE.match(a) and not PARAM_RE.match(b):
                yield n, "swap", m.start(2), "%s, %s" % (a, b), "%s, %s" % (b, a)


def apply(src, dst, line_no, column, old, new):
    with open(src) as f:
        lines = f.read().split("\n")
    line = lines[line_no - 1]
    if line[column:column + len(old)] != old:
        sys.exit("mutants.py: %s:%d:%d does not hold %r" % (src, line_no, column, old))
    lines[line_no - 1] = line[:column] + new + line[column + len(old):]
    with open(dst, "w") as f:
        f.write("\n".join(lines))


def main(argv):
    if len(argv) >= 2 and argv[1] == "list":
        for path in argv[2:]:
            for n, op, col, old, new in mutants_of(path):
                print("\t".join([path, str(n), op, str(col), old, new]))
        sys.stdout.flush()
        return 0
    if len(argv) == 8 and argv[1] == "apply":
        apply(argv[2], argv[3], int(argv[4]), int(argv[5]), argv[6], argv[7])
        return 0
    sys.stderr.write(__doc__)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
