"""Where one default answer's time goes, and the same answer on an older copy of the code side
by side: the CPU time of each part of ``Navigator.run`` (one request at a time, one thread, the
bundled model), on the dataset's test split as ``navplan bench translate`` meets it (most maps
seen for the first time) and on the floors dev set (its 28 buildings' maps cached after their
first answer). Writes results/profile-answer.json.

    python scripts/profile_answer.py                            # 200 test, 300 floors
    python scripts/profile_answer.py --against-src OLD/src      # and an older src beside it

Each source runs in a worker process of its own; the workers take turns request by request
(which goes first alternates), so both meet the same load on a shared machine. CPU time
(time.process_time), not wall time: a busy machine disturbs it less. The parts nest (the
candidates' decode loop holds the decoder's steps and the strategies' bookkeeping; the
encoding holds the graph encoder), so they do not sum to the whole.

It also times batched answers (``--batched-n`` test requests, ``--batch-sizes`` at a time:
answers a CPU second, the best of two rounds) and `navplan translate` of one instruction as a fresh process (``--starts`` runs of
interpreter, imports, model load, map load and one answer, the sources taking turns): its CPU
and wall time.
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parents[1]

# (module, attribute, the part's name): the functions timed, each where its caller looks it up
PARTS = [
    ("navplan.api", "Navigator.prepare", "prepare (checks, warnings)"),
    ("navplan.data.batch", "make_batch", "batch (a map's index tensors on a first visit)"),
    ("navplan.decode", "encode", "encoding"),
    ("navplan.model.translator", "Translator.encode_graphs", "  graph encoder (first visit)"),
    ("navplan.decode.rerank", "route_searches", "route search"),
    ("navplan.routes.search", "read_route", "  route reader"),
    ("navplan.routes.search", "ranked_walks", "  walks ranked"),
    ("navplan.decode.candidates", "candidates_in_one_pass", "candidates' decode loop"),
    ("navplan.decode.ensemble", "Ensemble.forward_decoder", "  decoder steps"),
    ("navplan.decode.candidates", "CandidateSearch.advance", "  strategies' bookkeeping"),
    ("navplan.decode.ensemble", "Ensemble.feed", "  next inputs (location read)"),
    ("navplan.decode.rerank", "rerank_decode", "reranker"),
    ("navplan.api", "weigh_reranked", "confidence, alternatives in words"),
    ("navplan.api", "plan_poses", "poses (a map's geometry on a first visit)"),
    ("navplan.api", "plan_in_words", "plan in words"),
]

TRANSLATE = ["-m", "navplan.apps.cli", "translate", "--map", "src/navplan/examples/floor.json",
             "--start", "O-12", "go out, turn left and enter the second door on the right"]


# ------------------------------------------------------------------------------ the worker

def instrument(spent: dict) -> None:
    """Wrap each of PARTS so that its CPU time adds up in ``spent``."""
    import importlib
    for module, attr, name in PARTS:
        owner = importlib.import_module(module)
        *path, fn = attr.split(".")
        for p in path:
            owner = getattr(owner, p)
        real = getattr(owner, fn)

        def timed(*a, _real=real, _name=name, **k):
            t = time.process_time()
            try:
                return _real(*a, **k)
            finally:
                spent[_name] = spent.get(_name, 0.0) + time.process_time() - t
        setattr(owner, fn, timed)


def worker(args) -> int:
    """Answer the requests the parent names on stdin ("test 3"), one a line; print each one's
    CPU seconds and its parts' as a JSON line (null: refused as unreadable)."""
    from navplan.api import Navigator
    from navplan.data.batch import example_items
    from navplan.data.dataset import dataset_for
    from navplan.core.errors import NavplanError
    from navplan.experiments.floors.devset import load_floors
    nav = Navigator.load(threads=1)
    ds = dataset_for(nav.model.config, args.data)
    regimes = {
        "test": [(" ".join(b.tokens), b.map, b.start)
                 for b in example_items(ds.examples["test"][:args.test], ds.maps)],
        "floors": [(it.instruction, fl.map, it.start)
                   for fl in load_floors(HERE / "data" / "floors") for it in fl.items][:args.floors]}
    many = [(" ".join(b.tokens), b.map, b.start)
            for b in example_items(ds.examples["test"][:args.batched_n], ds.maps)]
    spent: dict = {}
    instrument(spent)
    print(json.dumps({"ready": {k: len(v) for k, v in regimes.items()}}), flush=True)
    for line in sys.stdin:
        name, k = line.split()
        if name == "batched":     # the first batched_n test requests, batch_size k at a time
            prepared = []
            for text, m, start in many:
                try:
                    prepared.append(nav.prepare(text, m, start))
                except NavplanError:
                    pass
            t = time.process_time()
            nav.run(prepared, batch_size=int(k))
            print(json.dumps({"cpu": time.process_time() - t, "n": len(prepared)}), flush=True)
            continue
        text, m, start = regimes[name][int(k)]
        spent.clear()
        t = time.process_time()
        try:
            nav.run([nav.prepare(text, m, start)])
            took = time.process_time() - t
        except NavplanError:
            took = None
        print(json.dumps({"cpu": took, "parts": dict(spent)}), flush=True)
    return 0


# ------------------------------------------------------------------------------ the parent

def start_worker(src: str, args) -> subprocess.Popen:
    env = {**os.environ, "PYTHONPATH": src, "OMP_NUM_THREADS": "1"}
    cmd = [sys.executable, __file__, "--worker", "--test", str(args.test), "--floors",
           str(args.floors), "--batched-n", str(args.batched_n)] + (
        ["--data", args.data] if args.data else [])
    return subprocess.Popen(cmd, env=env, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                            text=True, cwd=HERE)


def ask(p: subprocess.Popen, request: str) -> dict:
    p.stdin.write(request + "\n")
    p.stdin.flush()
    return json.loads(p.stdout.readline())


def summary(answers: list[dict]) -> dict:
    got = [a for a in answers if a["cpu"] is not None]
    n = len(got)
    return {"n": n, "answer_cpu_ms_p50": statistics.median(a["cpu"] for a in got) * 1e3,
            "answer_cpu_ms_mean": statistics.fmean(a["cpu"] for a in got) * 1e3,
            "parts_cpu_ms_mean": {name: sum(a["parts"].get(name, 0.0) for a in got) / n * 1e3
                                  for _, _, name in PARTS}}


def time_starts(srcs: dict, runs: int) -> dict:
    """Per source: the CPU (user + system) and wall seconds of `navplan translate` as a fresh
    process, p50 over ``runs`` runs, the sources taking turns. Each source's bytecode is
    written first, as installing the package writes it (where PYTHONDONTWRITEBYTECODE is
    set, as on this project's shared machine, every run would otherwise compile the package
    from source: ~0.2 s no user pays)."""
    import compileall
    import resource
    for src in srcs.values():
        compileall.compile_dir(src, quiet=1)
    got = {name: {"cpu": [], "wall": []} for name in srcs}
    for _ in range(runs):
        for name, src in srcs.items():
            env = {**os.environ, "PYTHONPATH": src, "OMP_NUM_THREADS": "1"}
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            t = time.perf_counter()
            subprocess.run([sys.executable, *TRANSLATE], env=env, check=True, cwd=HERE,
                           stdout=subprocess.DEVNULL)
            wall = time.perf_counter() - t
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            got[name]["cpu"].append(after.ru_utime - before.ru_utime
                                    + after.ru_stime - before.ru_stime)
            got[name]["wall"].append(wall)
    return {name: {"runs": runs, "cpu_s_p50": statistics.median(v["cpu"]),
                   "wall_s_p50": statistics.median(v["wall"])} for name, v in got.items()}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--test", type=int, default=200, help="test instructions (in order)")
    ap.add_argument("--floors", type=int, default=300, help="floors dev instructions")
    ap.add_argument("--data", default=None, help="the dataset's directory (NAVPLAN_DATA)")
    ap.add_argument("--against-src", default=None,
                    help="another copy of the package's src, timed beside this checkout's")
    ap.add_argument("--starts", type=int, default=5, help="runs of `navplan translate`")
    ap.add_argument("--batched-n", type=int, default=256,
                    help="test requests answered in batches (answers a CPU second)")
    ap.add_argument("--batch-sizes", type=int, nargs="+", default=[64, 256])
    ap.add_argument("--json", default="results/profile-answer.json")
    ap.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.worker:
        return worker(args)
    from navplan.core.files import write_atomic
    from navplan.core.provenance import command_line, git_commit, machine_info, utc_now
    srcs = {"this checkout": str(HERE / "src")}
    if args.against_src:
        srcs["against"] = str(Path(args.against_src).resolve())
    out = {"command": command_line("python scripts/profile_answer.py", argv),
           "commit": git_commit(), "date": utc_now(), "machine": machine_info(),
           "against_src": args.against_src,
           "unit": "CPU ms per answer (the default decoder), one thread"}
    workers = {name: start_worker(src, args) for name, src in srcs.items()}
    sizes = {name: json.loads(p.stdout.readline())["ready"] for name, p in workers.items()}
    for regime in ("test", "floors"):
        n = min(s[regime] for s in sizes.values())
        answers: dict = {name: [] for name in workers}
        for k in range(min(5, n)):                # the model's own first calls, not timed
            for p in workers.values():
                ask(p, f"{regime} {k}")
        for k in range(n):
            names = list(workers) if k % 2 == 0 else list(workers)[::-1]
            for name in names:
                answers[name].append(ask(workers[name], f"{regime} {k}"))
        out[regime] = {name: summary(a) for name, a in answers.items()}
        for name, s in out[regime].items():
            print(f"{regime}, {name}: {s['n']} answers, CPU p50 {s['answer_cpu_ms_p50']:.1f} "
                  f"ms, mean {s['answer_cpu_ms_mean']:.1f} ms")
        for _, _, part in PARTS:
            print(f"  {part:<48} " + "  ".join(f"{s['parts_cpu_ms_mean'][part]:6.2f}"
                                               for s in out[regime].values()))
    # batched answers (the default decoder), each batch size's best of two rounds
    out["batched"] = {name: {} for name in workers}
    for size in args.batch_sizes:
        for _ in range(2):
            for name, p in workers.items():
                got = ask(p, f"batched {size}")
                rate = got["n"] / got["cpu"]
                best = out["batched"][name].get(str(size), 0.0)
                out["batched"][name][str(size)] = max(best, rate)
    for name, rates in out["batched"].items():
        print(f"batched answers ({name}, CPU): " + ", ".join(
            f"batch {size}: {rate:.0f}/s" for size, rate in rates.items()))
    for p in workers.values():
        p.stdin.close()
        p.wait()
    out["translate_start"] = {"command": "python " + " ".join(TRANSLATE),
                              **time_starts(srcs, args.starts)}
    for name, v in out["translate_start"].items():
        if isinstance(v, dict):
            print(f"navplan translate, a fresh process ({name}): CPU {v['cpu_s_p50']:.2f} s, "
                  f"wall {v['wall_s_p50']:.2f} s (p50 of {v['runs']})")
    out["machine_after"] = {"load_avg_1min": machine_info()["load_avg_1min"]}
    write_atomic(args.json, json.dumps(out, indent=2) + "\n")
    print(f"results: {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
