#!/usr/bin/env python3
"""Walks every triangle mesh of a corpus with `unfurl flatten FILE --method M` for each method given
(each with the default automatic pieces unless EXTRA says otherwise) and prints a Markdown table:
one row per mesh, one cell per method with pieces, seam length, flipped triangles, overlaps, mean
isometric distortion and time, or the one-line reason the mesh was refused; then one summary line
per method.

    bench/walk_corpus.py build/unfurl [--method lscm] [--method flipfree ...] [--timeout 120]
                         [--jobs 1] [--json FILE] [--cache FILE.jsonl [--cached-only]] [DIR ...]

DIRs default to build/cgal_data/data/meshes (libcgal-demo) and /usr/share/assimp/models
(assimp-testmodels). Files are taken by extension (.obj .off .gltf .glb .stl .ply); a file the
readers refuse is listed with its refusal like any other. A method may carry extra flags after a
colon: `--method "lscm:--pieces one"`. Exit status 1 when a flattened mesh has a flipped triangle or
an overlap, or a run crashed (a refusal is not a failure: it names its reason; a timeout is listed)."""
import argparse
import concurrent.futures
import json
import os
import resource
import signal
import subprocess
import sys
import tempfile

EXTS = (".obj", ".off", ".gltf", ".glb", ".stl", ".ply")


def meshes(dirs):
    for d in dirs:
        for root, subdirs, files in os.walk(d):
            subdirs.sort()
            for f in sorted(files):
                if f.lower().endswith(EXTS):
                    yield d, os.path.join(root, f)


def one_line(text):
    lines = [l.strip() for l in text.strip().splitlines() if l.strip()]
    line = lines[-1] if lines else "(no message)"
    return line.replace("|", "/")[:160]


def run_one(unfurl, path, method, timeout):
    """One flattening: a dict with the report's figures, or the refusal, timeout or crash."""
    name, _, extra = method.partition(":")
    with tempfile.TemporaryDirectory() as tmp:
        out, rep = os.path.join(tmp, "out.obj"), os.path.join(tmp, "report.json")
        cmd = [unfurl, "flatten", path, "--method", name, "--quiet", "--out", out, "--report", rep] + extra.split()
        limit = lambda: resource.setrlimit(resource.RLIMIT_CPU, (int(timeout), int(timeout) + 5))
        timing = os.path.join(tmp, "time.txt")  # GNU time: the command's user and system CPU seconds
        cmd = ["/usr/bin/time", "-f", "%U %S", "-o", timing] + cmd
        p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, preexec_fn=limit)
        try:
            _, err = p.communicate(timeout=10 * timeout)  # wall cap: a process stuck without using CPU
        except subprocess.TimeoutExpired:
            p.kill()
            p.communicate()
            return {"status": "timeout", "reason": f"not finished in {10 * timeout:.0f} s wall"}
        lines = open(timing).read().split("\n") if os.path.exists(timing) else []
        signalled = [l for l in lines if l.startswith("Command terminated by signal")]
        cpu = next((sum(map(float, l.split())) for l in lines if l and l[0].isdigit()), None)
        code = -int(signalled[0].split()[-1]) if signalled else p.returncode
        if code in (-signal.SIGXCPU, -signal.SIGKILL):
            return {"status": "timeout", "reason": f"not finished in {timeout:.0f} CPU s"}
        if code < 0 or code > 3:
            return {"status": "crash", "reason": f"exit {code}: {one_line(err)}"}
        if code != 0 or not os.path.exists(rep):
            return {"status": "refused", "reason": one_line(err)}
        j = json.load(open(rep))
    d = j["distortion"]
    overlaps = sum(x["count"] for x in j["problems"] if x["kind"] in ("overlap", "self_overlap"))
    other = sorted(set(x["kind"] for x in j["problems"]) - {"flipped", "overlap", "self_overlap"})
    return {"status": "flattened", "faces": j["triangles"], "pieces": j["pieces"], "seam": j["seam_length_mm"],
            "flips": d["flipped"], "overlaps": overlaps, "iso": d["isometric"]["mean"],
            "conf": d["conformal"]["mean"], "ms": j["time_ms"], "cpu": cpu, "other": other}


def cell(r):
    if r["status"] != "flattened":
        return f"{r['status']}: {r['reason']}"
    iso = "" if r["iso"] is None else f"{r['iso']:.3f}"
    text = f"{r['pieces']} · {r['seam']:.1f} · {r['flips']}/{r['overlaps']} · {iso} · {r['cpu']:.2f}"
    if r["other"]:
        text += " (" + ", ".join(r["other"]) + ")"
    return text


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("unfurl")
    ap.add_argument("dirs", nargs="*")
    ap.add_argument("--method", action="append")
    ap.add_argument("--timeout", type=float, default=60, help="CPU seconds per run (the wall cap is ten times it)")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--json", help="also write every result to this file")
    ap.add_argument("--cache", help="JSON lines of results: those already there are reused, new ones appended")
    ap.add_argument("--cached-only", action="store_true", help="run nothing: a run not in the cache is 'not run'")
    a = ap.parse_args()
    methods = a.method or ["lscm"]
    dirs = a.dirs or ["build/cgal_data/data/meshes", "/usr/share/assimp/models"]
    files = list(meshes(dirs))
    label = {path: os.path.basename(d.rstrip("/")) + "/" + os.path.relpath(path, d) for d, path in files}
    jobs = [(path, m) for _, path in files for m in methods]
    results = {}
    cached = {}
    if a.cache and os.path.exists(a.cache):
        for line in open(a.cache):
            r = json.loads(line)
            cached[(r.pop("mesh"), r.pop("method"))] = r
    for job in jobs:
        if (label[job[0]], job[1]) in cached:
            results[job] = cached[(label[job[0]], job[1])]
    if a.cached_only:
        for job in jobs:
            results.setdefault(job, {"status": "not run", "reason": "not in the cache"})
    cache = open(a.cache, "a") if a.cache else None
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        futures = {pool.submit(run_one, a.unfurl, job[0], job[1], a.timeout): job for job in jobs if job not in results}
        for f in concurrent.futures.as_completed(futures):
            job = futures[f]
            results[job] = f.result()
            if cache:
                cache.write(json.dumps({"mesh": label[job[0]], "method": job[1], **results[job]}) + "\n")
                cache.flush()
            print(f"[{len(results)}/{len(jobs)}] {label[job[0]]} {job[1]}: {cell(results[job])}", file=sys.stderr,
                  flush=True)

    print("Each cell: pieces · seam length (mm) · flipped triangles/overlaps · mean isometric · CPU s of the command, "
          "or why there is no result.\n")
    print("| mesh | faces | " + " | ".join(methods) + " |")
    print("|---|---|" + "---|" * len(methods))
    summary = {m: {"clean": 0, "problems": 0, "refused": 0, "timeout": 0, "crash": 0, "not run": 0, "bad": 0}
               for m in methods}
    for _, path in files:
        rs = [results[(path, m)] for m in methods]
        faces = next((str(r["faces"]) for r in rs if r["status"] == "flattened"), "")
        refusals = {r["reason"] for r in rs if r["status"] == "refused"}
        if len(refusals) == 1 and all(r["status"] == "refused" for r in rs):
            # The reader's refusal, the same for every method: said once.
            print(f"| {label[path]} | | refused: {refusals.pop()} |" + " |" * (len(methods) - 1))
        else:
            print(f"| {label[path]} | {faces} | " + " | ".join(cell(r) for r in rs) + " |")
        for m, r in zip(methods, rs):
            s = summary[m]
            if r["status"] == "flattened":
                s["problems" if r["other"] or r["flips"] or r["overlaps"] else "clean"] += 1
                s["bad"] += bool(r["flips"] or r["overlaps"])
            else:
                s[r["status"]] += 1
    print()
    bad = 0
    for m in methods:
        s = summary[m]
        bad += s["bad"] + s["crash"]
        print(f"- `{m}`: {len(files)} meshes: {s['clean']} flattened without problem, {s['problems']} with a "
              f"problem reported, {s['refused']} refused, {s['timeout']} not finished, {s['crash']} crashed; "
              f"{s['bad']} with flipped triangles or overlaps" + (f"; {s['not run']} not run" if s["not run"] else ""))
    if a.json:
        with open(a.json, "w") as f:
            json.dump([{"mesh": label[p], "method": m, **r} for (p, m), r in results.items()], f, indent=1)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
