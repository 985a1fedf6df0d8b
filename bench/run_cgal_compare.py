#!/usr/bin/env python3
"""Regenerates the section "Against the peers" of bench/README.md: Unfurl's mesh methods (one piece and
automatic pieces) beside CGAL 5.5's parameterizations on meshes of libcgal-demo (discs, closed, with
holes, higher genus, several parts) and of assimp-testmodels (OBJ, STL, PLY), each run of
build/bench/unfurl_cgal_compare (bench/cgal_compare.cpp) in its own process under a timeout.

    bench/run_cgal_compare.py [--build build] [--timeout 120] [--jobs 1] [--no-readme]
                              [--cache FILE.jsonl [--rerun METHOD ...]] [--rows METHOD ...] [MESH ...]

Configures BUILD with -DUNFURL_BUILD_CGAL_COMPARE=ON and builds unfurl_cgal_compare (minutes the first
time), extracts libcgal-demo's meshes under BUILD/cgal_data when they are missing, prints the tables
and, unless --no-readme, writes them between the cgal markers of bench/README.md. Times are wall and
process CPU seconds of the flattening alone; the ratio column is CPU time over CGAL's LSCM on the same
mesh in the same run. --timeout is in CPU seconds per run. --cache keeps every result (JSON lines, one per
mesh and method): results already there are reused, new ones appended; --rerun METHOD runs that method
again on every mesh (its new result replaces the cached one), so one method can be remeasured after a
change without redoing the rest (rerun cgal-lscm with it, for the ratio column). --rows METHOD (repeatable)
runs only those methods and cgal-lscm (for the ratio column) and replaces only those methods' rows of
the README's table, leaving every other row and the totals as they are: a method remeasured without
a cache of the rest."""
import argparse
import concurrent.futures
import json
import os
import resource
import signal
import subprocess
import sys

CGAL_MESHES = ["nefertiti.off", "mushroom.off", "three_peaks.off", "patch-01.off", "lion-head.off",
               "mannequin-devil.off", "elephant-with-holes.off", "cow.off", "elephant.off", "homer.off",
               "double-torus-example.off", "blobby_3cc.off"]
ASSIMP_MESHES = ["OBJ/WusonOBJ.obj", "OBJ/spider.obj", "STL/sphereWithHole.stl", "STL/Spider_binary.stl",
                 "PLY/Wuson.ply", "PLY/pond.0.ply"]
METHODS = ["lscm/one", "arap/one", "flipfree/one", "lae/one", "lscm/auto", "arap/auto", "flipfree/auto",
           "lae/auto", "geodesic/auto", "relax/auto", "cgal-lscm", "cgal-arap", "cgal-dcm", "cgal-dap", "cgal-iap", "cgal-mvc"]


def run(exe, path, method, timeout, scratch):
    limit = lambda: resource.setrlimit(resource.RLIMIT_CPU, (int(timeout), int(timeout) + 5))
    try:  # the wall cap, ten times the CPU limit, for a process stuck without using CPU
        # In a scratch folder: CGAL's iterative authalic method writes last_solve.off where it runs.
        p = subprocess.run([os.path.abspath(exe), os.path.abspath(path), method], capture_output=True, text=True,
                           timeout=10 * timeout, preexec_fn=limit, cwd=scratch)
    except subprocess.TimeoutExpired:
        return {"status": "timeout", "reason": f"not finished in {10 * timeout:.0f} s wall"}
    if p.returncode in (-signal.SIGXCPU, -signal.SIGKILL):
        return {"status": "timeout", "reason": f"not finished in {timeout:.0f} CPU s"}
    lines = [l for l in p.stdout.splitlines() if l.startswith("{")]
    if p.returncode != 0 or not lines:
        return {"status": "crash", "reason": f"exit {p.returncode}: {(p.stderr.strip().splitlines() or [''])[-1][:120]}"}
    return json.loads(lines[-1])


def f3(v):
    return "" if v is None else f"{v:.3f}" if v < 1000 else f"{v:.2g}"


def row(label, m, r, base):
    ratio = f"{r['cpu_ms'] / base:.2f}" if base else ""
    other = f" ({r['other']})" if r["other"] else ""
    return (f"| {label} | {m} | {r['pieces']} | {r['seam']:.1f} | {r['flips']} | {r['overlaps']} | "
            f"{f3(r['iso'])}{other} | {f3(r['conf'])} | {r['wall_ms'] / 1000:.2f} | {r['cpu_ms'] / 1000:.2f} | {ratio} |")


def mesh_name(path):
    return os.path.relpath(path, "/usr/share/assimp/models") if path.startswith("/usr/share/assimp") else os.path.basename(path)


def replace_rows(paths, results, rows, no_readme):
    """--rows: the flattened rows of `rows` printed and put in place of the README's rows of the same mesh
    and method (a mesh or method without a row there, or not flattened now, is left as it is)."""
    new = {}
    for path in paths:
        rs = results[path]
        base = rs["cgal-lscm"].get("cpu_ms") if rs["cgal-lscm"]["status"] == "flattened" else None
        for m in rows:
            r = rs[m]
            if r["status"] == "flattened":
                new[(mesh_name(path), m)] = row(f"{mesh_name(path)} ({r['faces']} faces)", m, r, base)
                print(new[(mesh_name(path), m)])
            else:
                print(f"{mesh_name(path)} {m}: {r['status']}: {r['reason']} (its row left as it is)")
    if no_readme:
        return 0
    readme = "bench/README.md"
    lines = open(readme).read().split("\n")
    begin, end = lines.index("<!-- cgal:begin -->"), lines.index("<!-- cgal:end -->")
    replaced = 0
    for i in range(begin + 1, end):
        c = [x.strip() for x in lines[i].strip().strip("|").split("|")]
        key = (c[0].split(" (")[0], c[1]) if len(c) > 2 else None
        if key in new:
            lines[i] = new[key]
            replaced += 1
    open(readme, "w").write("\n".join(lines))
    print(f"replaced {replaced} rows of bench/README.md (Against the peers)", file=sys.stderr)
    return 0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default="build")
    ap.add_argument("--timeout", type=float, default=120, help="CPU seconds per run (the wall cap is ten times it)")
    ap.add_argument("--jobs", type=int, default=1, help="meshes run at once")
    ap.add_argument("--no-readme", action="store_true")
    ap.add_argument("--cache", help="JSON lines of results: those already there are reused, new ones appended")
    ap.add_argument("--rerun", action="append", default=[], choices=METHODS,
                    help="run this method again even where the cache has it")
    ap.add_argument("--rows", action="append", default=[], choices=METHODS,
                    help="run only this method (and cgal-lscm) and replace only its rows in the README")
    ap.add_argument("meshes", nargs="*")
    a = ap.parse_args()
    os.chdir(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    subprocess.run(["cmake", "-S", ".", "-B", a.build, "-DUNFURL_BUILD_CGAL_COMPARE=ON"], check=True,
                   stdout=subprocess.DEVNULL)
    subprocess.run(["cmake", "--build", a.build, "-j2", "--target", "unfurl_cgal_compare"], check=True,
                   stdout=subprocess.DEVNULL)
    data = os.path.join(a.build, "cgal_data", "data", "meshes")
    if not os.path.exists(os.path.join(data, "lion-head.off")):
        os.makedirs(os.path.join(a.build, "cgal_data"), exist_ok=True)
        subprocess.run(["tar", "-xzf", "/usr/share/doc/libcgal-dev/data.tar.gz", "-C",
                        os.path.join(a.build, "cgal_data"), "data/meshes"], check=True)
    paths = a.meshes or ([os.path.join(data, m) for m in CGAL_MESHES] +
                         [os.path.join("/usr/share/assimp/models", m) for m in ASSIMP_MESHES])
    exe = os.path.join(a.build, "bench", "unfurl_cgal_compare")
    scratch = os.path.join(a.build, "cgal_scratch")
    os.makedirs(scratch, exist_ok=True)

    out = ["| mesh | method | pieces | seam | flips | overlaps | isometric | conformal | wall s | CPU s | CPU / CGAL LSCM |",
           "|---|---|---|---|---|---|---|---|---|---|---|"]
    totals = {m: {"flattened": 0, "clean": 0, "refused": 0, "timeout": 0, "crash": 0} for m in METHODS}
    cached = {}
    if a.cache and os.path.exists(a.cache):
        for line in open(a.cache):
            r = json.loads(line)
            cached[(r.pop("path"), r.pop("run_method"))] = r  # a later line replaces an earlier one
    cache = open(a.cache, "a") if a.cache else None

    methods = [m for m in METHODS if m in a.rows or m == "cgal-lscm"] if a.rows else METHODS

    def run_all(path):
        out = {}
        for m in methods:
            if (path, m) in cached and m not in a.rerun:
                out[m] = cached[(path, m)]
                continue
            out[m] = run(exe, path, m, a.timeout, scratch)
            if cache:
                cache.write(json.dumps({"path": path, "run_method": m, **out[m]}) + "\n")
                cache.flush()
        return out

    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        results = dict(zip(paths, pool.map(run_all, paths)))
    if a.rows:
        return replace_rows(paths, results, a.rows, a.no_readme)
    for path in paths:
        name = mesh_name(path)
        rs = results[path]
        base = rs["cgal-lscm"].get("cpu_ms") if rs["cgal-lscm"]["status"] == "flattened" else None
        faces = next((r["faces"] for r in rs.values() if r["status"] == "flattened"), None)
        label = f"{name} ({faces} faces)" if faces else name
        shown = set()
        for m in METHODS:
            r = rs[m]
            t = totals[m]
            if r["status"] != "flattened":
                t[r["status"]] += 1
                # CGAL's methods refused for one reason: one row.
                same = [k for k in METHODS if k.startswith("cgal-") and rs[k].get("reason") == r["reason"]]
                if m.startswith("cgal-") and len(same) > 1:
                    if r["reason"] in shown:
                        continue
                    shown.add(r["reason"])
                    out.append(f"| {label} | {', '.join(same)} | {r['status']}: {r['reason']} | | | | | | | | |")
                else:
                    out.append(f"| {label} | {m} | {r['status']}: {r['reason'].replace('|', '/')[:150]} | | | | | | | | |")
                continue
            t["flattened"] += 1
            t["clean"] += not (r["flips"] or r["overlaps"])
            out.append(row(label, m, r, base))
    out += ["", f"| method | of {len(paths)} meshes: flattened | without flips or overlaps | refused | not finished | crashed |",
            "|---|---|---|---|---|---|"]
    for m in METHODS:
        t = totals[m]
        out.append(f"| {m} | {t['flattened']} | {t['clean']} | {t['refused']} | {t['timeout']} | {t['crash']} |")
    table = "\n".join(out)
    print(table)
    if not a.no_readme:
        readme = "bench/README.md"
        text = open(readme).read()
        begin, end = "<!-- cgal:begin -->", "<!-- cgal:end -->"
        text = text[: text.index(begin)] + begin + "\n" + table + "\n" + end + text[text.index(end) + len(end):]
        open(readme, "w").write(text)
        print("updated bench/README.md (Against the peers)", file=sys.stderr)


if __name__ == "__main__":
    sys.exit(main())
