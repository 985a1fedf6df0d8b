#!/usr/bin/env python3
"""Regenerates the generated parts of README.md from the programs themselves, so the README stays
true: the command-line reference (each `unfurl <command> --help`, and `unfurl-viewer --help`) between
<!-- cli:begin --> and <!-- cli:end -->, and the table of scalar fields (from `unfurl surfaces`)
between <!-- fields:begin --> and <!-- fields:end -->.

usage: docs/update_readme.py BUILD_DIR [--check]
  --check  exit 1 (and say what differs) instead of writing, if README.md is out of date (CTest)
"""
import os
import re
import subprocess
import sys

COMMANDS = ["sample", "flatten", "render", "analyze", "info", "surfaces", "demo", "curve"]


def run(args):
    return subprocess.run(args, check=True, capture_output=True, text=True).stdout


def cli_block(build, old):
    parts = []
    for c in COMMANDS:
        parts.append("=== " + c + "\n" + run([os.path.join(build, "unfurl"), c, "--help"]).rstrip("\n"))
    viewer = os.path.join(build, "unfurl-viewer")
    if os.path.exists(viewer):
        parts.append("=== unfurl-viewer\n" + run([viewer, "--help"]).rstrip("\n"))
    else:  # a build without the viewer (UNFURL_BUILD_VIEWER=OFF) keeps the README's viewer part
        m = re.search(r"\n(=== unfurl-viewer\n.*?)\n```\n<!-- cli:end -->", old, re.S)
        if m:
            parts.append(m.group(1))
    return "```\n" + "\n".join(parts) + "\n```"


def fields_table(build):
    out = run([os.path.join(build, "unfurl"), "surfaces"])
    lines = out.split("\n")
    start = next(i for i, l in enumerate(lines) if l.startswith("Fields"))
    rows = ["| field | on | range | colour scale | what it is |", "|---|---|---|---|---|"]
    i = start + 1
    while i + 1 < len(lines) and lines[i].startswith("  "):
        head, doc = lines[i].strip(), lines[i + 1].strip()
        m = re.match(r"(\S+)\s+(face|vertex)\s+(.*); (\S+)$", head)
        if not m:
            raise SystemExit("cannot parse field line: " + head)
        name, loc, rng, cmap = m.groups()
        rows.append(f"| `{name}` | {loc} | {rng} | {cmap} | {doc} |")
        i += 2
    return "\n".join(rows)


def replace(text, tag, body):
    pattern = re.compile(r"(<!-- %s:begin -->\n).*?(\n<!-- %s:end -->)" % (tag, tag), re.S)
    if not pattern.search(text):
        raise SystemExit("README.md lacks the <!-- %s:begin/end --> markers" % tag)
    return pattern.sub(lambda m: m.group(1) + body + m.group(2), text)


def main():
    if len(sys.argv) < 2:
        raise SystemExit(__doc__)
    build, check = sys.argv[1], "--check" in sys.argv[2:]
    readme = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "README.md")
    old = open(readme).read()
    new = replace(replace(old, "cli", cli_block(build, old)), "fields", fields_table(build))
    if check:
        if new != old:
            import difflib
            diff = difflib.unified_diff(old.splitlines(), new.splitlines(), "README.md", "generated", lineterm="", n=1)
            print("\n".join(list(diff)[:40]))
            print("README.md is out of date: run docs/update_readme.py " + build)
            sys.exit(1)
        return
    if new != old:
        open(readme, "w").write(new)
        print("updated README.md")


if __name__ == "__main__":
    main()
