#!/usr/bin/env python3
"""SDPLIB: `lmi sdpa` against the Python Clarabel wheel, problem by problem, in
one run (see bench/README.md). Usage:

    python3 bench/sdplib.py LMI_EXE SDPLIB_DIR [--timeout S] [--kkt auto,qdldl]
                            [--only a,b] [--out FILE.md]

For each problem listed in SDPLIB_DIR/README.md: `lmi sdpa --clarabel-json`
writes the problem exactly as lmi hands it to Clarabel, with lmi's settings;
bench/clarabel_json.py solves it with the wheel (same settings); then
`lmi sdpa --json --kkt K` for each K solves it as a user would (read, solve
with retries, check, verify). Every run has its own time limit (`timeout`):
one that hits it is reported as `timeout`.
Columns: Python solve_time (Clarabel's own) and wall (setup + solve), lmi's
solve (setup + solve, all attempts) and Clarabel's own solve_time of the answer's
attempt, the whole lmi process, and the ratios lmi solve / Python wall.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def published(sdplib):
    rows = []
    with open(os.path.join(sdplib, "README.md")) as f:
        for line in f:
            m = re.match(r"\|\s*([A-Za-z0-9_-]+)\s*\|\s*\d+\s*\|\s*\d+\s*\|\s*([^|]+)\|", line)
            if m and os.path.exists(os.path.join(sdplib, m.group(1) + ".dat-s")):
                v = m.group(2).strip()
                try:
                    rows.append((m.group(1), float(v)))
                except ValueError:
                    rows.append((m.group(1), v))
    return rows


def run(cmd, timeout):
    t0 = time.perf_counter()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, time.perf_counter() - t0
    return p, time.perf_counter() - t0


def rel(v, pub):
    if isinstance(pub, float) and v is not None:
        return abs(v - pub) / max(1e-12, abs(pub))
    return None


def fmt(x, f="{:.2f}"):
    return "-" if x is None else f.format(x)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("lmi")
    ap.add_argument("sdplib")
    ap.add_argument("--timeout", type=float, default=300.0)
    ap.add_argument("--kkt", default="auto")
    ap.add_argument("--only", default="")
    ap.add_argument("--out", default="")
    a = ap.parse_args()
    kkts = [k for k in a.kkt.split(",") if k]
    only = [k for k in a.only.split(",") if k]
    tmp = tempfile.mkdtemp(prefix="lmi-bench-")
    head = "| problem | published | Python status, obj rel.err | Python solve_time s | Python wall s |"
    sep = "|---|---:|---|---:|---:|"
    for k in kkts:
        head += f" lmi {k}: status, rel.err, kkt, attempts | lmi {k} solve s (Clarabel's) | lmi {k} process s | {k} solve / Python wall |"
        sep += "---|---:|---:|---:|"
    lines = [head, sep]
    print(head, flush=True)
    print(sep, flush=True)
    ratios = {k: [] for k in kkts}
    t_all = time.perf_counter()
    for name, pub in published(a.sdplib):
        if only and name not in only:
            continue
        path = os.path.join(a.sdplib, name + ".dat-s")
        js = os.path.join(tmp, name + ".json")
        subprocess.run([a.lmi, "sdpa", path, "--clarabel-json", js], check=True)
        p, wall = run([sys.executable, os.path.join(HERE, "clarabel_json.py"), js], a.timeout)
        os.remove(js)
        if p is None:
            py, pycell = None, f"timeout ({a.timeout:.0f} s)"
        elif p.returncode != 0:
            py, pycell = None, "error: " + (p.stderr.strip().splitlines() or ["?"])[-1][:60]
        else:
            py = json.loads(p.stdout.strip().splitlines()[-1])
            e = rel(py["objective"], pub)
            pycell = f"{py['status']}, {fmt(e, '{:.1e}')}"
        row = f"| {name} | {pub if isinstance(pub, str) else f'{pub:.6e}'} | {pycell} | " + (
            f"{py['solve_time']:.3f} | {py['wall']:.3f} |" if py else "- | - |"
        )
        for k in kkts:
            q, pwall = run([a.lmi, "sdpa", path, "--json", "--kkt", k], a.timeout)
            if q is None:
                row += f" timeout ({a.timeout:.0f} s) | - | > {a.timeout:.0f} | - |"
                continue
            try:
                o = json.loads(q.stdout)
            except json.JSONDecodeError:
                row += " error | - | - | - |"
                continue
            e = rel(o.get("objective"), pub)
            t = o["timings"]
            kkt = (o.get("kkt") or {}).get("solver", "")
            row += (
                f" {o['status']}{'' if o['certified'] else ' (not certified)'}, {fmt(e, '{:.1e}')}, {kkt}, {len(o['attempts'])}"
                f" | {t['solve']:.3f} ({t.get('clarabel_solve', 0):.3f}) | {pwall:.2f} |"
            )
            if py:
                r = t["solve"] / py["wall"]
                ratios[k].append(r)
                row += f" {r:.2f}x |"
            else:
                row += " - |"
        print(row, flush=True)
        lines.append(row)
    lines.append("")
    for k in kkts:
        rs = sorted(ratios[k])
        if rs:
            within = sum(r <= 1.2 for r in rs)
            geo = 1.0
            for r in rs:
                geo *= r
            geo **= 1.0 / len(rs)
            lines.append(
                f"lmi --kkt {k}: solve / Python wall over {len(rs)} problems: geometric mean {geo:.2f}x, "
                f"median {rs[len(rs) // 2]:.2f}x, max {rs[-1]:.2f}x; {within} within 1.2x"
            )
    lines.append(f"whole SDPLIB run: {time.perf_counter() - t_all:.0f} s (timeout {a.timeout:.0f} s per run)")
    for l in lines[-len(kkts) - 1:]:
        print(l)
    if a.out:
        with open(a.out, "w") as f:
            f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
