#!/usr/bin/env python3
"""checkLinks.py ROOT: every relative link of README.md and docs/*.md points at a file of
the repository, and every #anchor at a heading of the file it names (GitHub's rule: the
heading lower-cased, punctuation other than '-' and '_' dropped, spaces to '-', a
repeated heading numbered -1, -2, ...). Prints each broken link with its file and line,
and exits 1 if there is one.

checkLinks.py -self-test: the anchor rule on headings of known GitHub anchors, and a
broken link and anchor caught in a scratch tree.
"""
import os
import re
import sys
import tempfile

LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")
FENCE = re.compile(r"^\s*(```|~~~)")


def anchor(heading):
    a = heading.strip().lower()
    a = re.sub(r"[^\w\- ]", "", a)      # \w keeps letters, digits and '_'
    return a.replace(" ", "-")


def prose_lines(path):
    """(line number, line) of PATH outside ``` and ~~~ fences."""
    fenced = False
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            if FENCE.match(line):
                fenced = not fenced
            elif not fenced:
                yield number, line


def headings(path):
    seen, out = {}, set()
    for _, line in prose_lines(path):
        m = re.match(r"^#{1,6}\s+(.*?)\s*#*\s*$", line)
        if not m:
            continue
        a = anchor(m.group(1))
        n = seen.get(a, 0)
        out.add(a if n == 0 else "%s-%d" % (a, n))
        seen[a] = n + 1
    return out


def broken_links(root, files):
    cache, bad = {}, []
    for rel in files:
        path = os.path.join(root, rel)
        for number, line in prose_lines(path):
            for target in LINK.findall(line):
                if re.match(r"^[a-z]+:", target):      # http:, https:, mailto:
                    continue
                name, _, frag = target.partition("#")
                dest = os.path.normpath(os.path.join(os.path.dirname(path), name)) if name else path
                if not os.path.exists(dest):
                    bad.append("%s:%d: %s: no file %s" % (rel, number, target, os.path.relpath(dest, root)))
                    continue
                if frag and dest.endswith(".md"):
                    if dest not in cache:
                        cache[dest] = headings(dest)
                    if frag not in cache[dest]:
                        bad.append("%s:%d: %s: no heading #%s in %s" % (rel, number, target, frag,
                                                                      os.path.relpath(dest, root)))
    return bad


def markdown_files(root):
    files = ["README.md"] if os.path.exists(os.path.join(root, "README.md")) else []
    docs = os.path.join(root, "docs")
    if os.path.isdir(docs):
        files += sorted("docs/" + f for f in os.listdir(docs) if f.endswith(".md"))
    return files


def self_test():
    cases = {
        "Speed against error (flap tank, lambda = 0.25 m, 12 periods)":
            "speed-against-error-flap-tank-lambda--025-m-12-periods",
        "Every result the README's table has held (2026-12-13 to 2026-12-25)":
            "every-result-the-readmes-table-has-held-2026-12-13-to-2026-12-25",
        "The default tutorial (./Allrun)": "the-default-tutorial-allrun",
        "mDBC walls (experimental)": "mdbc-walls-experimental",
    }
    ok = all(anchor(h) == a for h, a in cases.items())
    with tempfile.TemporaryDirectory() as d:
        os.mkdir(os.path.join(d, "docs"))
        with open(os.path.join(d, "docs", "a.md"), "w") as f:
            f.write("# A\n\n## Two words\n\n## Two words\n\n```\n## not a heading\n[x](nowhere.md)\n```\n")
        with open(os.path.join(d, "README.md"), "w") as f:
            f.write("[ok](docs/a.md#two-words) [ok](docs/a.md#two-words-1) [web](https://example.org/x)\n"
                    "[bad](docs/b.md) [bad](docs/a.md#three-words) [bad](docs/a.md#not-a-heading)\n")
        bad = broken_links(d, markdown_files(d))
        ok = ok and len(bad) == 3 and all(b.startswith("README.md:2:") for b in bad)
    print("checkLinks self-test:", "passed" if ok else "FAILED", *([] if ok else bad), sep="\n  ")
    return 0 if ok else 1


def main(argv):
    if len(argv) == 2 and argv[1] == "-self-test":
        return self_test()
    if len(argv) != 2:
        print(__doc__)
        return 2
    root = argv[1]
    files = markdown_files(root)
    bad = broken_links(root, files)
    for b in bad:
        print(b)
    print("checkLinks: %d files, %d broken links" % (len(files), len(bad)))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
