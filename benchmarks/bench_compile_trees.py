"""Benchmark: one tree's cold compile against another's, the two at once (one core each).

Each round starts both trees' ``bench_compile.py`` child (each tree's own, read from its file) at the
same moment, each pinned to a core of its own with an empty cache, so that whatever else the
machine does falls on both alike; the order of the cores alternates.  Printed: each round's CPU
seconds (the child's, compile and run) per tree and their ratio new / old (below 1.0: the new tree
compiles faster), then the median ratio.

    python benchmarks/bench_compile_trees.py OLD_TREE NEW_TREE [models...] --rounds 4
"""

from __future__ import annotations

import argparse
import ast
import json
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

from bench_compile import DEFAULT_MODELS
from _harness import table

#: appended to the child: its own CPU time, printed last
CPU_LINE = "\nimport resource as _r; _u = _r.getrusage(_r.RUSAGE_SELF); print('CPU', _u.ru_utime + _u.ru_stime)\n"


def child_of(tree: Path) -> str:
    """The CHILD program of a tree's bench_compile.py."""
    for node in ast.parse((tree / "benchmarks" / "bench_compile.py").read_text()).body:
        if isinstance(node, ast.Assign) and getattr(node.targets[0], "id", "") == "CHILD":
            return ast.literal_eval(node.value)
    raise SystemExit(f"{tree}: benchmarks/bench_compile.py has no CHILD")


def round_of(model: str, trees: list[Path], cores: list[int]) -> dict:
    procs = {}
    with tempfile.TemporaryDirectory(prefix="mscache-pair-") as tmp:
        for tree, core in zip(trees, cores):
            cache = os.path.join(tmp, str(core))
            env = dict(os.environ, MOTIONSIM_CACHE=cache, NUMBA_CACHE_DIR=os.path.join(cache, "numba"),
                       PYTHONPATH=str(tree / "src"), NUMBA_NUM_THREADS="1")
            procs[tree] = subprocess.Popen(["taskset", "-c", str(core), sys.executable, "-c", child_of(tree) + CPU_LINE,
                                            model], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
        out = {}
        for tree, p in procs.items():
            so, se = p.communicate()
            if p.returncode:
                raise SystemExit(f"{tree} {model}: failed\n{se[-2000:]}")
            lines = so.strip().splitlines()
            out[tree] = (float(lines[-1].split()[1]), json.loads(lines[-2]))
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("old", type=Path)
    ap.add_argument("new", type=Path)
    ap.add_argument("models", nargs="*")
    ap.add_argument("--rounds", type=int, default=4)
    a = ap.parse_args(argv)
    rows = []
    for model in a.models or DEFAULT_MODELS:
        ratios, cpu_old, cpu_new = [], [], []
        for r in range(a.rounds):
            got = round_of(model, [a.old, a.new], [0, 1] if r % 2 == 0 else [1, 0])
            (co, do), (cn, dn) = got[a.old], got[a.new]
            ratios.append(cn / co)
            cpu_old.append(co)
            cpu_new.append(cn)
            print(f"{model} round {r}: old {co:.1f} s (drive {do['drive']:.1f}, batch {do['batch']:.1f}), new {cn:.1f} s "
                  f"(drive {dn['drive']:.1f}, batch {dn['batch']:.1f}), new/old {cn / co:.3f}", flush=True)
        rows.append([model, a.rounds, f"{statistics.median(cpu_old):.1f}", f"{statistics.median(cpu_new):.1f}",
                     f"{statistics.median(ratios):.3f}", f"{min(ratios):.3f}-{max(ratios):.3f}"])
    table(rows, ["model", "rounds", "old CPU s (median)", "new CPU s (median)", "new/old (median)", "range"])


if __name__ == "__main__":
    main()
