#!/usr/bin/env python3
"""The table "Every mesh method at 10k, 100k and 1M faces (issue 13)" of bench/README.md from
bench/run_method_table.sh's output.

usage: format_method_table.py OUT_DIR "72 225 [708]" README.md
Replaces everything between '<!-- methods:begin -->' and '<!-- methods:end -->'. A row (method and
pieces) with no case in OUT_DIR keeps its cells from the table already there (an earlier run, its
own load and baseline), and the text says which rows were kept and at what load each was made (a
row kept by the earlier table keeps the load that table gave it; a row newly kept gets the earlier
table's own load). geodesic and relax have automatic pieces only (no one-piece row).
"""
import json
import os
import re
import sys

METHODS = ["lscm", "arap", "flipfree", "lae", "geodesic", "relax"]
PIECES = [("one", "one piece"), ("auto", "automatic pieces")]
# The first seed's mesh methods have no one-piece mode: their pieces grow around initial curves
# (mesh_pieces.h) until every face is covered, so they have the automatic row only.
PIECE_METHODS = {"geodesic", "relax"}
ROWS = [(m, p, pname) for m in METHODS for p, pname in PIECES if not (m in PIECE_METHODS and p == "one")]


def parse_time(path):
    if not os.path.exists(path):
        return None
    text = open(path).read()
    if "exit " not in text and "User time (seconds)" not in text:
        return None  # still running
    if "exit " in text:
        m = re.search(r"exit (\d+)", text)
        return {"failed": int(m.group(1))}
    get = lambda key: float(re.search(re.escape(key) + r":\s*([0-9.]+)", text).group(1))
    return {"cpu": get("User time (seconds)") + get("System time (seconds)"),
            "rss_mb": get("Maximum resident set size (kbytes)") / 1024.0}


def parse_report(path):
    if not os.path.exists(path):
        return None
    r = json.load(open(path))
    d = r.get("distortion", {})
    return {"pieces": r.get("pieces"), "iso": (d.get("isometric") or {}).get("mean"), "flipped": d.get("flipped"),
            "faces": r.get("triangles"), "problems": len(r.get("problems", []))}


def old_rows(readme):
    """Per table of the existing block (0 time, 1 baseline, 2 memory, 3 quality), row label -> line."""
    text = open(readme).read()
    begin, end = "<!-- methods:begin -->", "<!-- methods:end -->"
    if begin not in text:
        return []
    tables, current = [], None
    for line in text[text.index(begin):text.index(end)].splitlines():
        if line.startswith("| method |"):
            current = {}
            tables.append(current)
        elif current is not None and line.startswith("| ") and not line.startswith("|---"):
            current[line.split("|")[1].strip()] = line
        elif not line.startswith("|"):
            current = None
    return tables


def main(out_dir, sizes, readme):
    sizes = sizes.split()
    previous = old_rows(readme)
    cases = {}
    for tag in ("new", "base"):
        for m in METHODS:
            for p, _ in PIECES:
                for n in sizes:
                    stem = os.path.join(out_dir, f"{tag}_{m}_{p}_{n}")
                    t = parse_time(stem + ".time")
                    if t is None:
                        continue
                    rep = parse_report(stem + ".json") if "failed" not in t else None
                    cases[(tag, m, p, n)] = (t, rep)
    faces = {}
    text = open(readme).read()
    m_head = re.search(r"<!-- methods:begin -->.*?\n(\| method \|[^\n]*)", text, re.S)
    if m_head:  # the face counts of the earlier run, for sizes not run now
        old = [c.strip().split()[0] for c in m_head.group(1).split("|")[2:-1]]
        faces.update({n: int(f) for n, f in zip(sizes, old) if f.isdigit()})
    m_load = re.search(r"<!-- methods:begin -->\s*Load average at the start ([^(]*?) \(", text)
    old_load = m_load.group(1) if m_load else "?"
    # Rows kept already by the earlier table keep the load of the run that made them (so that after
    # several partial runs each kept row still names its own run's load, not the last run's).
    kept_load = {}
    m_kept = re.search(r"Rows kept from earlier runs, each with its own baseline and smallest time: (.*?)\.\n", text)
    if m_kept:
        for rows, kept_run_load in re.findall(r"\s*([^()]+?) \(load average at the start ([^()]*)\);?", m_kept.group(1)):
            for label in rows.split("; "):
                kept_load[label.strip()] = kept_run_load
    for (tag, m, p, n), (t, rep) in cases.items():
        if rep and rep.get("faces"):
            faces[n] = rep["faces"]
    ran = {(m, p) for (tag, m, p, n) in cases}
    kept = [f"{m}, {pname}" for m, p, pname in ROWS if (m, p) not in ran
            and len(previous) > 0 and f"{m}, {pname}" in previous[0]
            and any(c.strip() not in ("", "-") for c in previous[0][f"{m}, {pname}"].split("|")[2:-1])]

    def row(table, m, p, pname, line):
        label = f"{m}, {pname}"
        if (m, p) not in ran and len(previous) > table and label in previous[table]:
            return previous[table][label]
        return line

    ok_times = [t["cpu"] for (tag, *_), (t, _) in cases.items() if tag == "new" and "cpu" in t]
    smallest = min(ok_times) if ok_times else 1.0
    load = lambda f: open(os.path.join(out_dir, f)).read().strip().split("load average:")[-1].strip() \
        if os.path.exists(os.path.join(out_dir, f)) else "?"
    core = open(os.path.join(out_dir, "core.txt")).read().strip() \
        if os.path.exists(os.path.join(out_dir, "core.txt")) else "0"
    out = []
    out.append(f"Load average at the start {load('load_start.txt')}, at the end {load('load_end.txt')} (2 CPUs shared "
               f"with other builds: CPU times of a shared core). Opened hemisphere meshes (radius 50 mm), one core "
               f"(`taskset -c {core}`, OMP_NUM_THREADS=1), one run per case. CPU seconds (user + sys) of the whole "
               f"`unfurl flatten` (reading, flattening, checks, writing), in brackets the ratio to the smallest "
               f"time of the table ({smallest:.2f} s); `-` not run; stopped: given up at the limit (or by hand)."
               + (" Rows kept from earlier runs, each with its own baseline and smallest time: " + "; ".join(
                   f"{'; '.join(k for k in kept if kept_load.get(k, old_load) == load)} (load average at the start {load})"
                   for load in dict.fromkeys(kept_load.get(k, old_load) for k in kept)) + "."
                  if kept else ""))
    out.append("")
    head = "| method | " + " | ".join(f"{faces.get(n, '?')} faces" for n in sizes) + " |"
    out.append(head)
    out.append("|---|" + "---:|" * len(sizes))

    def cell(key, what):
        if key not in cases:
            return "-"
        t, rep = cases[key]
        if "failed" in t:
            return {124: "stopped (limit)", 137: "stopped (limit)", 143: "stopped (by hand)"}.get(
                t["failed"], f"exit {t['failed']}")
        if what == "time":
            return f"{t['cpu']:.2f} ({t['cpu'] / smallest:.0f})" if t["cpu"] / smallest >= 10 else \
                f"{t['cpu']:.2f} ({t['cpu'] / smallest:.1f})"
        if what == "rss":
            return f"{t['rss_mb']:.0f}"
        if what == "quality" and rep:
            iso = rep["iso"]
            return f"{rep['pieces']} / {iso:.4f} / {rep['flipped']}" if iso is not None else f"{rep['pieces']} / - / {rep['flipped']}"
        return "-"

    for m, p, pname in ROWS:
        out.append(row(0, m, p, pname,
                       f"| {m}, {pname} | " + " | ".join(cell(("new", m, p, n), "time") for n in sizes) + " |"))
    row_of = row
    if any(k[0] == "base" for k in cases) or len(previous) > 1 and any(previous[1].get(k) for k in kept):
        out.append("")
        out.append("The same cases with the main branch's build before this work (baseline, interleaved in the same "
                   "run), CPU seconds and in brackets baseline / new:")
        out.append("")
        out.append(head)
        out.append("|---|" + "---:|" * len(sizes))
        for m, p, pname in ROWS:
            cells = []
            for n in sizes:
                b, nw = cases.get(("base", m, p, n)), cases.get(("new", m, p, n))
                if not b or "cpu" not in b[0]:
                    cells.append(cell(("base", m, p, n), "time") if b else "-")
                elif not nw or "cpu" not in nw[0]:
                    cells.append(f"{b[0]['cpu']:.2f}")
                else:
                    cells.append(f"{b[0]['cpu']:.2f} ({b[0]['cpu'] / nw[0]['cpu']:.2f})")
            out.append(row_of(1, m, p, pname, f"| {m}, {pname} | " + " | ".join(cells) + " |"))
    out.append("")
    out.append("Peak memory (maximum resident set size of the run, MB; the new build):")
    out.append("")
    out.append(head)
    out.append("|---|" + "---:|" * len(sizes))
    for m, p, pname in ROWS:
        out.append(row(2, m, p, pname,
                       f"| {m}, {pname} | " + " | ".join(cell(("new", m, p, n), "rss") for n in sizes) + " |"))
    out.append("")
    out.append("Pieces / area-weighted mean isometric distortion / flipped triangles of each result (the new build):")
    out.append("")
    out.append(head)
    out.append("|---|" + "---:|" * len(sizes))
    for m, p, pname in ROWS:
        out.append(row(3, m, p, pname,
                       f"| {m}, {pname} | " + " | ".join(cell(("new", m, p, n), "quality") for n in sizes) + " |"))
    text = open(readme).read()
    begin, end = "<!-- methods:begin -->", "<!-- methods:end -->"
    block = begin + "\n" + "\n".join(out) + "\n" + end
    if begin in text:
        text = text[: text.index(begin)] + block + text[text.index(end) + len(end):]
    else:
        text += "\n" + block + "\n"
    open(readme, "w").write(text)


if __name__ == "__main__":
    main(*sys.argv[1:4])
