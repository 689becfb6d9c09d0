#!/usr/bin/env bash
# Lists every function in src/ and tools/ (*.cpp, *.h) longer than N lines
# (default 100), one per line as `file:line: name (L lines)`, where L counts
# from the first line of the signature to the closing brace. Exits 1 if any
# is found, 0 otherwise.
#   scripts/long-functions.sh [N]
#
# A brace-matching scan, not a parser: comments, literals and preprocessor
# lines are blanked; namespace, class, struct, union and extern "C" bodies are
# searched for functions; any other block (a function body, with its lambdas,
# an enum, an initializer) is skipped as a whole.
set -euo pipefail
cd "$(dirname "$0")/.."

limit=${1:-100}
if ! [[ $limit =~ ^[0-9]+$ ]]; then
  echo "usage: $0 [N]" >&2
  exit 2
fi

mapfile -t files < <(find src tools -type f \( -name '*.cpp' -o -name '*.h' \) | LC_ALL=C sort)
exec python3 - "$limit" "${files[@]}" <<'PY'
import re
import sys


def blank(text):
    """The text with comments, string and character literals and
    preprocessor lines replaced by spaces (newlines kept)."""
    out = list(text)
    i, n = 0, len(text)

    def wipe(a, b):
        for j in range(a, b):
            if out[j] != "\n":
                out[j] = " "

    at_line_start = True
    while i < n:
        c = text[i]
        if c == "\n":
            at_line_start = True
            i += 1
            continue
        if at_line_start and c in " \t":
            i += 1
            continue
        if at_line_start and c == "#":  # a directive, with its continuation lines
            j = i
            while j < n and (text[j] != "\n" or text[j - 1] == "\\"):
                j += 1
            wipe(i, j)
            i = j
            continue
        at_line_start = False
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            wipe(i, j)
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            wipe(i, j)
            i = j
        elif c == "R" and i + 1 < n and text[i + 1] == '"' and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            m = re.match(r'R"([^ ()\\]{0,16})\(', text[i:])
            if not m:
                i += 1
                continue
            j = text.find(")" + m.group(1) + '"', i)
            j = n if j < 0 else j + len(m.group(1)) + 2
            wipe(i + 1, j - 1)
            i = j
        elif c == '"' or (c == "'" and not (i > 0 and text[i - 1].isalnum())):  # ' after a digit: 1'000
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            wipe(i + 1, min(j, n))
            i = j + 1
        else:
            i += 1
    return "".join(out)


def matching(text, i, open_c, close_c):
    """Index of the bracket closing the one at i (len(text) if none)."""
    depth = 0
    for j in range(i, len(text)):
        if text[j] == open_c:
            depth += 1
        elif text[j] == close_c:
            depth -= 1
            if depth == 0:
                return j
    return len(text)


def strip_templates(head):
    """The head without leading `template <...>` clauses."""
    while True:
        m = re.match(r"\s*template\s*<", head)
        if not m:
            return head
        depth, j = 0, m.end() - 1
        while j < len(head):
            if head[j] == "<":
                depth += 1
            elif head[j] == ">":
                depth -= 1
                if depth == 0:
                    break
            j += 1
        head = head[j + 1:]


SCOPE = re.compile(r"\s*(?:\[\[[^\]]*\]\]\s*)*(?:(?:inline|typedef|export)\s+)*(namespace|struct|class|union|enum)\b")
EXTERN = re.compile(r"\s*extern\s*\"[^\"]*\"\s*$")
LABEL = re.compile(r"^\s*(?:public|private|protected)\s*:(?!:)")
QUALIFIERS = re.compile(
    r"^\s*(?:(?:const|volatile|noexcept(?:\s*\([^()]*\))?|override|final|mutable|&&|&|throw\s*\(\s*\))\s*)*"
    r"(?:->[^{};]*)?$")
NAME = re.compile(r"(~?\s*operator\s*(?:\(\s*\)|[^\s(]+)|~?[A-Za-z_]\w*(?:\s*<[^()]*>)?(?:\s*::\s*~?[A-Za-z_]\w*)*)\s*$")
CONTROL = {"if", "for", "while", "switch", "catch", "return", "sizeof", "decltype", "alignof", "static_assert"}


def signature(head):
    """(name, has ctor-initializer) if head looks like a function signature, else None."""
    head = strip_templates(head)
    # The parameter list opens at the first "(" after the name; an "operator()"
    # name holds one of its own.
    op = re.search(r"\boperator\s*\(\s*\)\s*\(", head)
    open_at = op.end() - 1 if op else head.find("(")
    if open_at < 0:
        return None
    before = head[:open_at]
    if re.search(r"(?<![=!<>])=(?!=)", re.sub(r"\boperator\s*\S+$", "", before)):
        return None  # an initializer: `auto f = [] (...) {`, `T x = T(...) {`
    name = NAME.search(before)
    if not name:
        return None
    name = re.sub(r"\s+", "", name.group(1))
    if name.split("::")[-1] in CONTROL:
        return None
    close_at = matching(head, open_at, "(", ")")
    if close_at >= len(head):
        return None
    rest = head[close_at + 1:]
    if QUALIFIERS.match(rest):
        return name, False
    m = re.match(r"^\s*(?:(?:const|noexcept|&&|&)\s*)*:(?!:)", rest)
    if m:
        return name, True
    return None


def scan(path, text, limit, found):
    code = blank(text)
    line_of = [0] * (len(code) + 1)
    line = 1
    for i, c in enumerate(code):
        line_of[i] = line
        if c == "\n":
            line += 1
    line_of[len(code)] = line

    head_start = 0
    i, n = 0, len(code)
    while i < n:
        c = code[i]
        if c == ";":
            head_start = i + 1
        elif c == "}":
            head_start = i + 1  # the end of a searched scope
        elif c == "{":
            head = code[head_start:i]
            label = LABEL.match(head)
            offset = label.end() if label else 0
            head = head[offset:]
            scope = SCOPE.match(strip_templates(head))
            if scope and scope.group(1) == "enum":
                i = matching(code, i, "{", "}")  # no functions in an enum
                head_start = i + 1
            elif scope or EXTERN.match(head):
                head_start = i + 1  # search inside: a class's member functions, ...
            else:
                sig = signature(head)
                prev = code[head_start:i].rstrip()
                if sig and sig[1] and prev and (prev[-1].isalnum() or prev[-1] in "_>"):
                    # A brace initializer in a constructor's initializer list.
                    i = matching(code, i, "{", "}") + 1
                    continue
                end = matching(code, i, "{", "}")
                if sig:
                    start = head_start + offset + (len(head) - len(head.lstrip()))
                    first = line_of[start]
                    lines = line_of[min(end, n)] - first + 1
                    if lines > limit:
                        found.append((path, first, sig[0], lines))
                i = end
                head_start = i + 1
        i += 1


def main():
    limit = int(sys.argv[1])
    found = []
    for path in sys.argv[2:]:
        with open(path, encoding="utf-8", errors="replace") as f:
            scan(path, f.read(), limit, found)
    for path, line, name, lines in found:
        print(f"{path}:{line}: {name} ({lines} lines)")
    return 1 if found else 0


sys.exit(main())
PY
