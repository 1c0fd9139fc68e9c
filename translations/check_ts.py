#!/usr/bin/env python3
"""Fails when a translatable string of the sources is missing from a .ts file or untranslated.

Runs lupdate over the source folders into a scratch .ts and compares: every (context, source,
comment) it finds must be in the given .ts with a finished, non-empty translation (all plural
forms) that keeps the source's %1..%99 and %n place markers. Also fails on a macro that wraps a
translation macro (#define TR(text) QT_TRANSLATE_NOOP("ctx", text)): lupdate does not expand
macros, so the texts marked with it would never reach the .ts file.
"""
import argparse
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET


def messages(path):
    out = {}
    for ctx in ET.parse(path).getroot().iter("context"):
        name = ctx.findtext("name") or ""
        for m in ctx.iter("message"):
            key = (name, m.findtext("source") or "", m.findtext("comment") or "")
            out[key] = m
    return out


# A #define whose body calls a marker lupdate knows: lupdate reads the call sites, not the body.
WRAPPER = re.compile(r"^\s*#\s*define\s+(\w+)\b.*\b(QT_TR_NOOP|QT_TRANSLATE_NOOP3?|QT_TR_N_NOOP|"
                     r"QT_TRANSLATE_N_NOOP3?|tr|translate|qtTrId)\s*\(", re.M)


def hidden_markers(folders):
    found = []
    for folder in folders:
        for root, _, files in os.walk(folder):
            for name in sorted(files):
                if not name.endswith((".cpp", ".h")):
                    continue
                path = os.path.join(root, name)
                with open(path, encoding="utf-8", errors="replace") as f:
                    for m in WRAPPER.finditer(f.read()):
                        found.append(f"{path}: macro {m.group(1)} wraps {m.group(2)}(); lupdate does not "
                                     f"expand macros, so mark the texts with {m.group(2)}() itself")
    return found


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--lupdate", required=True)
    ap.add_argument("--ts", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("sources", nargs="+")
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    fresh = os.path.join(a.work, "fresh_" + os.path.basename(a.ts))
    if os.path.exists(fresh):
        os.remove(fresh)
    r = subprocess.run([a.lupdate, "-silent", "-locations", "none", "-extensions", "cpp,h", *a.sources,
                        "-ts", fresh], capture_output=True, text=True)
    if r.returncode != 0 or not os.path.exists(fresh):
        print("lupdate failed:", r.stdout, r.stderr, file=sys.stderr)
        return 1
    found = messages(fresh)
    if not found:
        print("lupdate found no translatable strings in", a.sources, file=sys.stderr)
        return 1
    have = messages(a.ts)
    problems = hidden_markers(a.sources)
    for (ctx, src, comment), _ in sorted(found.items()):
        where = f"[{ctx}] {src!r}"
        m = have.get((ctx, src, comment))
        if m is None:
            problems.append(f"missing from {os.path.basename(a.ts)}: {where}")
            continue
        t = m.find("translation")
        if t is None or t.get("type") in ("unfinished", "vanished", "obsolete"):
            problems.append(f"not translated: {where}")
            continue
        forms = [f.text or "" for f in t.findall("numerusform")] if m.get("numerus") == "yes" else [t.text or ""]
        if not forms or any(not f.strip() for f in forms):
            problems.append(f"empty translation: {where}")
            continue
        markers = set(re.findall(r"%(?:\d+|n)", src))
        for f in forms:
            if m.get("numerus") == "yes" and len(forms) > 1:
                lost = markers - set(re.findall(r"%(?:\d+|n)", f)) - {"%n"}
            else:
                lost = markers - set(re.findall(r"%(?:\d+|n)", f))
            if lost:
                problems.append(f"translation {f!r} drops {sorted(lost)}: {where}")
    for p in problems:
        print(p, file=sys.stderr)
    if problems:
        print(f"{len(problems)} of {len(found)} strings need work; run "
              "`cmake --build build --target bimesh_studio_lupdate` and translate them "
              "(e.g. with linguist)", file=sys.stderr)
        return 1
    print(f"all {len(found)} strings of the sources are translated in {os.path.basename(a.ts)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
