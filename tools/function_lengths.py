#!/usr/bin/env python3
"""Lists the length in lines of every function defined in C++ files, longest first.

    tools/function_lengths.py scenarios/              # every function under scenarios/
    tools/function_lengths.py --max 80 scenarios/     # exit 1 naming those longer than 80 lines

A function's length runs from the first line of its signature (a template<> line included, the comment above
it not) to its closing brace; lambdas count in the function that holds them. The scan is lexical (comments,
string and character literals and preprocessor lines blanked, braces matched), which is enough for code that
compiles: namespace, class and initializer braces are told apart from function bodies by what precedes them.
"""
import argparse
import os
import re
import signal
import sys

SOURCE_SUFFIXES = (".cc", ".h", ".cpp", ".hpp")
# What may follow a function's parameter list before its body: qualifiers, a trailing return type.
AFTER_PARAMETERS = re.compile(r"^\s*((const|noexcept|override|final|mutable|volatile|&&|&)\s*)*(->\s*[\w:<>,\s*&]+)?\s*$")
# A constructor's member initializer list, whose last member is initialized: `) : a_(1), b_{2}`.
INIT_LIST = re.compile(r"\)\s*(noexcept\s*)?:(?!:)")


def blank(text):
    """The text with comments, literals and preprocessor lines replaced by spaces (newlines kept)."""
    out = []
    i, n = 0, len(text)
    line_start = True
    while i < n:
        c = text[i]
        if line_start and c == "#":
            while i < n and text[i] != "\n":  # a directive, with its continuation lines
                if text[i] == "\\" and i + 1 < n and text[i + 1] == "\n":
                    out.append(" \n")
                    i += 2
                    continue
                out.append(" ")
                i += 1
            continue
        if c == "/" and text.startswith("//", i):
            while i < n and text[i] != "\n":
                out.append(" ")
                i += 1
            continue
        if c == "/" and text.startswith("/*", i):
            end = text.find("*/", i + 2)
            end = n if end < 0 else end + 2
            out.append(re.sub(r"[^\n]", " ", text[i:end]))
            i = end
            continue
        raw = re.match(r'(?:u8|[uUL])?R"([^()\\ ]{0,16})\(', text[i:i + 24])
        if raw and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            end = text.find(")" + raw.group(1) + '"', i + raw.end())
            end = n if end < 0 else end + len(raw.group(1)) + 2
            out.append('"' + re.sub(r"[^\n]", " ", text[i + 1:end - 1]) + '"')
            i = end
            continue
        if c == "'" and i > 0 and text[i - 1].isalnum() and i + 1 < n and text[i + 1].isalnum():
            out.append(" ")  # a digit separator: 1'000
            i += 1
            continue
        if c in "\"'":
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            out.append(c + " " * (j - i - 1) + c)
            i = j + 1
            continue
        out.append(c)
        line_start = c == "\n" or (line_start and c in " \t")
        i += 1
    return "".join(out)


def function_name(signature):
    """The name in a signature: what precedes its first parenthesis ("Recorder::close", "TEST(Suite, Case)")."""
    s = " ".join(signature.split())
    s = re.sub(r"^template\s*<.*?>\s*", "", s)
    if "=" in s.split("(")[0]:  # a lambda at namespace scope: its variable
        return s.split("=")[0].split()[-1] + " (lambda)"
    head = s.split("(")[0].split()
    name = head[-1] if head else "?"
    if name.startswith("TEST") or name.isupper():
        close = s.find(")")
        return s[: close + 1].split()[-1] if close > 0 else name
    return name


def functions(path):
    """(name, first line, last line) of every function defined in the file at `path`."""
    with open(path, encoding="utf-8", errors="replace") as f:
        text = blank(f.read())
    found = []
    stack = []  # (kind, first line of a function); kind: ns, class, func, block, init
    start = 0   # where the current declaration begins
    line = 1
    line_at = [0] * (len(text) + 1)
    for i, c in enumerate(text):
        line_at[i] = line
        if c == "\n":
            line += 1
    for i, c in enumerate(text):
        if c == ";" and not any(k in ("func", "init") for k, _ in stack):
            start = i + 1
        elif c == "{":
            if any(k == "func" for k, _ in stack):
                stack.append(("block", 0))
                continue
            chunk = text[start:i]
            s = chunk.strip()
            first = start + len(chunk) - len(chunk.lstrip())
            if re.match(r"^(inline\s+)?namespace\b", s) or re.match(r'^extern\s+"\s*"$', s):
                stack.append(("ns", 0))
                start = i + 1
            elif re.search(r"\b(class|struct|union|enum)\b", s) and "(" not in s:
                stack.append(("class", 0))
                start = i + 1
            elif ")" in s and (AFTER_PARAMETERS.match(s[s.rfind(")") + 1:]) or
                               (INIT_LIST.search(s) and s.endswith((")", "}")))):
                stack.append(("func", line_at[first]))
                found.append([function_name(s), line_at[first], None])
            else:
                stack.append(("init", 0))  # a brace initializer: the declaration goes on
        elif c == "}" and stack:
            kind, _ = stack.pop()
            if kind == "func" and not any(k == "func" for k, _ in stack):
                for entry in reversed(found):
                    if entry[2] is None:
                        entry[2] = line_at[i]
                        break
                start = i + 1
            elif kind in ("ns", "class"):
                start = i + 1
    return [tuple(e) for e in found if e[2] is not None]


def source_files(paths):
    for p in paths:
        if os.path.isdir(p):
            for root, dirs, files in os.walk(p):
                dirs.sort()
                for name in sorted(files):
                    if name.endswith(SOURCE_SUFFIXES):
                        yield os.path.join(root, name)
        else:
            yield p


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("paths", nargs="+", help="files or folders (searched for .cc, .h, .cpp, .hpp)")
    parser.add_argument("--max", type=int, help="exit 1 if a function is longer than this many lines; list those")
    parser.add_argument("--top", type=int, default=0, help="list only the N longest (default: all)")
    args = parser.parse_args()
    rows = []
    for path in source_files(args.paths):
        for name, first, last in functions(path):
            rows.append((last - first + 1, path, first, name))
    rows.sort(key=lambda r: (-r[0], r[1], r[2]))
    if args.max is not None:
        rows = [r for r in rows if r[0] > args.max]
    if args.top:
        rows = rows[: args.top]
    for length, path, first, name in rows:
        print(f"{length:5d}  {path}:{first}  {name}")
    if args.max is not None and rows:
        print(f"{len(rows)} function(s) longer than {args.max} lines", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    signal.signal(signal.SIGPIPE, signal.SIG_DFL)  # | head
    sys.exit(main())
