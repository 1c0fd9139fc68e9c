#!/usr/bin/python3
"""`bimesh quality --json` must agree with the independent judge meshcheck.py on real meshes:
angles to 0.01 degrees, counts and topology exactly, area and volume to 1e-9 relative. Files that
meshcheck cannot read must get a clear result from bimesh (read with warnings, or exit 3 with a
message naming the file), never a crash. Exit 77 (skipped) when the data or meshcheck's Python
packages are missing."""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

ANGLE_TOL = 0.01


def run(cmd, **kw):
    return subprocess.run(cmd, capture_output=True, text=True, timeout=600, **kw)


def compare(name, ours, theirs, failures):
    def close(a, b, tol, rel=False):
        if rel:
            return abs(a - b) <= tol * max(1.0, abs(b))
        return abs(a - b) <= tol

    def check(section, key, tol=None, rel=False):
        if key not in theirs.get(section, {}):
            return
        a, b = ours[section][key], theirs[section][key]
        ok = (a == b) if tol is None else close(a, b, tol, rel)
        if not ok:
            failures.append(f"{name}: {section}.{key}: bimesh {a} vs meshcheck {b}")

    if ours["vertices"] != theirs["vertices"]:
        failures.append(f"{name}: vertices: bimesh {ours['vertices']} vs meshcheck {theirs['vertices']}")
    if "tets" in theirs:
        for key in ("count", "vertices_used", "inverted", "faces_shared_by_more_than_2", "under_10deg"):
            check("tets", key)
        for key in ("min_dihedral", "max_dihedral", "p01_dihedral"):
            check("tets", key, ANGLE_TOL)
        check("tets", "volume", 1e-9, rel=True)
    for key in ("triangles", "closed", "nonmanifold_edges", "border_edges", "euler"):
        check("surface", key)
    for key in ("min_angle", "max_angle"):
        check("surface", key, ANGLE_TOL)
    check("surface", "area", 1e-9, rel=True)
    check("surface", "volume", 1e-9, rel=True)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bimesh", required=True)
    ap.add_argument("--meshcheck", required=True)
    ap.add_argument("--data", required=True)
    args = ap.parse_args()
    if not os.path.exists(os.path.join(args.data, "MANIFEST.md")):
        print(f"SKIP: no shared data at {args.data}")
        return 77
    probe = run(["/usr/bin/python3", "-c", "import numpy, scipy, meshio"])
    if probe.returncode != 0 or not os.path.exists(args.meshcheck):
        print("SKIP: meshcheck.py or its packages (python3-numpy, python3-scipy, python3-meshio) are missing")
        return 77

    files = []
    for sub in ("surface-bio", "surface-geom"):
        d = os.path.join(args.data, sub)
        files += [os.path.join(d, f) for f in sorted(os.listdir(d))]
    # A real tet mesh made by TetGen, when it is installed.
    tmp = tempfile.mkdtemp(prefix="bimesh-agree-")
    if shutil.which("tetgen"):
        shutil.copy(os.path.join(args.data, "surface-geom", "pmp_bunny_adaptive.off"), os.path.join(tmp, "bunny.off"))
        r = run(["tetgen", "-pq1.2", "-Q", os.path.join(tmp, "bunny.off")])
        if r.returncode == 0:
            files.append(os.path.join(tmp, "bunny.1.ele"))
            for ext in ("vtu", "msh", "mesh", "vtk"):
                out = os.path.join(tmp, f"bunny_tets.{ext}")
                if run([args.bimesh, "convert", "-q", os.path.join(tmp, "bunny.1.ele"), out]).returncode == 0:
                    files.append(out)
    else:
        print("note: tetgen is not installed; no tet mesh compared")

    failures, compared = [], 0
    for path in files:
        name = os.path.basename(path)
        mine = run([args.bimesh, "quality", "--json", path])
        judge = run(["/usr/bin/python3", args.meshcheck, path])
        if judge.returncode != 0:
            # meshcheck cannot read it: bimesh must read it, or refuse it clearly.
            if mine.returncode == 0:
                print(f"{name}: meshcheck cannot read it; bimesh reads it ({len(json.loads(mine.stdout)['warnings'])} warnings)")
            elif mine.returncode == 3 and name in mine.stderr:
                print(f"{name}: meshcheck cannot read it; bimesh refuses it: {mine.stderr.strip()}")
            else:
                failures.append(f"{name}: bimesh exit {mine.returncode}: {mine.stderr.strip()}")
            continue
        if mine.returncode != 0:
            failures.append(f"{name}: meshcheck reads it, bimesh exit {mine.returncode}: {mine.stderr.strip()}")
            continue
        compare(name, json.loads(mine.stdout), json.loads(judge.stdout), failures)
        compared += 1
        print(f"{name}: agrees" if not any(f.startswith(name + ":") for f in failures) else f"{name}: DIFFERS")
    shutil.rmtree(tmp, ignore_errors=True)
    for f in failures:
        print("FAIL", f)
    print(f"{compared} meshes compared, {len(failures)} differences")
    return 1 if failures or compared < 10 else 0


if __name__ == "__main__":
    sys.exit(main())
