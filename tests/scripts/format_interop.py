#!/usr/bin/python3
"""Files bimesh writes must open in meshio (ParaView's and FEniCS's reader) and in Gmsh, with
the right counts and markers. Exit 77 (skipped) when meshio is missing."""
import argparse
import json
import math
import os
import shutil
import subprocess
import sys


def run(cmd):
    return subprocess.run(cmd, capture_output=True, text=True, timeout=600)


def icosphere_off(path, levels=3):
    t = (1 + math.sqrt(5)) / 2
    pts = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
           (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    tris = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6),
            (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7),
            (9, 8, 1)]
    for _ in range(levels):
        mid, nxt = {}, []
        def m(i, j):
            k = (min(i, j), max(i, j))
            if k not in mid:
                a, b = pts[i], pts[j]
                pts.append(tuple((a[c] + b[c]) / 2 for c in range(3)))
                mid[k] = len(pts) - 1
            return mid[k]
        for a, b, c in tris:
            ab, bc, ca = m(a, b), m(b, c), m(c, a)
            nxt += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        tris = nxt
    pts = [tuple(x / math.sqrt(sum(y * y for y in p)) for x in p) for p in pts]
    with open(path, "w") as f:
        f.write(f"OFF\n{len(pts)} {len(tris)} 0\n")
        for p in pts:
            f.write("%r %r %r\n" % p)
        for tr in tris:
            f.write("3 %d %d %d\n" % tr)
    return len(pts), len(tris)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bimesh", required=True)
    ap.add_argument("--meshcheck", required=True)
    ap.add_argument("--work", required=True)
    args = ap.parse_args()
    try:
        import meshio  # noqa: F401
    except ImportError:
        print("SKIP: python3-meshio is not installed")
        return 77
    import meshio
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)
    failures = []
    sphere = os.path.join(args.work, "sphere.off")
    nv, nf = icosphere_off(sphere)

    for ext in ("ply", "stl", "obj", "vtu", "msh", "mesh"):
        out = os.path.join(args.work, f"sphere.{ext}")
        r = run([args.bimesh, "convert", "-q", sphere, out])
        if r.returncode != 0:
            failures.append(f"convert sphere.{ext}: {r.stderr}")
            continue
        m = meshio.read(out)
        tris = sum(len(c.data) for c in m.cells if c.type == "triangle")
        if tris != nf:
            failures.append(f"meshio reads {tris} triangles from sphere.{ext}, expected {nf}")
        print(f"sphere.{ext}: meshio reads {len(m.points)} points, {tris} triangles")

    # A tet mesh with regions and markers: from TetGen when it is there.
    if not shutil.which("tetgen"):
        print("note: tetgen is not installed; tet formats checked on surfaces only")
    else:
        r = run(["tetgen", "-pq1.3", "-Q", sphere])
        ele = os.path.join(args.work, "sphere.1.ele")
        if r.returncode != 0 or not os.path.exists(ele):
            failures.append("tetgen failed: " + r.stdout + r.stderr)
        else:
            ref = json.loads(run([args.bimesh, "quality", "--json", ele]).stdout)
            for ext, opts in (("vtu", []), ("vtk", []), ("vtk", ["-W", "encoding=binary"]), ("msh", []),
                              ("msh", ["-W", "msh_version=2.2"]), ("mesh", []), ("node", [])):
                tag = ext + ("-" + opts[1] if opts else "")
                out = os.path.join(args.work, f"tets-{tag.replace('=', '_')}.{ext}")
                r = run([args.bimesh, "convert", "-q", *opts, ele, out])
                if r.returncode != 0:
                    failures.append(f"convert {tag}: {r.stderr}")
                    continue
                if ext != "node":
                    m = meshio.read(out)
                    tets = sum(len(c.data) for c in m.cells if c.type == "tetra")
                    markers = [k for k in m.cell_data if k in ("marker", "gmsh:physical", "medit:ref")]
                    if tets != ref["tets"]["count"] or not markers:
                        failures.append(f"meshio reads {tets} tets and markers {markers} from {tag}")
                    print(f"{tag}: meshio reads {len(m.points)} points, {tets} tets, markers in {markers}")
                back = json.loads(run([args.bimesh, "quality", "--json", out]).stdout)
                for key in ("count", "min_dihedral", "max_dihedral"):
                    if back["tets"][key] != ref["tets"][key]:
                        failures.append(f"{tag}: tets.{key} {back['tets'][key]} after conversion, {ref['tets'][key]} before")
                if ext == "msh" and shutil.which("gmsh"):
                    g = run(["gmsh", "-check", out])
                    if g.returncode != 0 or "Error" in g.stdout + g.stderr:
                        failures.append(f"gmsh cannot read {tag}: {g.stdout[-500:]}{g.stderr[-500:]}")
                    else:
                        print(f"{tag}: gmsh -check passes")
            # Binary MSH files as Gmsh itself writes them must read back the same.
            if shutil.which("gmsh"):
                src = os.path.join(args.work, "tets-msh.msh")
                for fmt in ("msh41", "msh22"):
                    out = os.path.join(args.work, f"gmsh-binary-{fmt}.msh")
                    g = run(["gmsh", src, "-0", "-bin", "-format", fmt, "-o", out])
                    if g.returncode != 0:
                        failures.append(f"gmsh could not write {fmt}: {g.stderr[-300:]}")
                        continue
                    r = run([args.bimesh, "quality", "--json", out])
                    if r.returncode != 0:
                        failures.append(f"bimesh cannot read Gmsh's binary {fmt}: {r.stderr}")
                        continue
                    back = json.loads(r.stdout)
                    if back["tets"]["count"] != ref["tets"]["count"] or \
                            abs(back["tets"]["min_dihedral"] - ref["tets"]["min_dihedral"]) > 1e-9 or \
                            back["surface"]["triangles"] != ref["surface"]["triangles"]:
                        failures.append(f"Gmsh's binary {fmt} reads back as {back['tets']} / {back['surface']['triangles']} triangles")
                    else:
                        print(f"gmsh binary {fmt}: bimesh reads the same tets, minimum dihedral and boundary")
    for f in failures:
        print("FAIL", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
