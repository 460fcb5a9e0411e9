#!/usr/bin/env python3
"""Checks that the examples of docs/api.md (and README.md) are the compiled ones.

Usage: check_snippets.py docs/api.md tests/docs [MORE.md ...]
Every `// [example-begin NAME]` ... `// [example-end]` region of tests/docs/*.cpp must appear in
one of the Markdown files as the fenced code block that follows the line
`<!-- example: NAME -->`, character for character, and every such marker must name a region.
Exit 0 when all match, 1 otherwise.
"""

import glob
import os
import re
import sys


def regions(directory):
    out = {}
    for path in sorted(glob.glob(os.path.join(directory, "*.cpp"))):
        name, lines = None, []
        with open(path) as f:
            for line in f:
                m = re.match(r"^// \[example-begin (\S+)\]\s*$", line)
                if m:
                    name, lines = m.group(1), []
                elif line.startswith("// [example-end]") and name:
                    out[name] = ("".join(lines), path)
                    name = None
                elif name:
                    lines.append(line)
    return out


def blocks(markdown):
    out = {}
    with open(markdown) as f:
        text = f.read()
    for m in re.finditer(r"<!-- example: (\S+) -->\s*\n```cpp\n(.*?)```", text, re.S):
        out[m.group(1)] = m.group(2)
    return out


def main(argv):
    if len(argv) < 2:
        sys.stderr.write(__doc__)
        return 2
    code, docs = regions(argv[1]), {}
    for md in [argv[0]] + argv[2:]:
        docs.update(blocks(md))
    where = " or ".join([argv[0]] + argv[2:])
    bad = 0
    for name, (text, path) in code.items():
        if name not in docs:
            print("%s: example '%s' is not in %s (expected '<!-- example: %s -->' before its code block)"
                  % (path, name, where, name))
            bad += 1
        elif docs[name] != text:
            a, b = text.splitlines(), docs[name].splitlines()
            line = next((i for i, (x, y) in enumerate(zip(a, b)) if x != y), min(len(a), len(b)))
            print("%s: example '%s' differs from %s at line %d of the example:\n  code: %r\n  docs: %r"
                  % (path, name, where, line + 1, a[line] if line < len(a) else "<end>",
                     b[line] if line < len(b) else "<end>"))
            bad += 1
    for name in docs:
        if name not in code:
            print("%s: example '%s' has no compiled source in %s" % (where, name, argv[1]))
            bad += 1
    print("%d examples checked, %d differ" % (len(code), bad))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
