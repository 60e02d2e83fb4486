"""Two reranker settings side by side, paired over requests: exact share on the dataset's dev
and the floors dev set (cross-validated as scripts/fit_rerank.py does) and on the held-out
floors sets' answers as a new building gets them (each set answered by weights fitted without
its buildings), with 95% bootstrap intervals of the difference.

    python scripts/rerank_verdict.py --a l2=0.001,floors_weight=3,blind_weight=0 \
        --b l2=0.001,floors_weight=1,blind_weight=3 --json results/rerank-blind/verdict.json
"""
from __future__ import annotations

import argparse
import json
import random
import sys
from pathlib import Path

from fit_rerank import BLIND_ANSWERS, NewBuildings, held_out, load_blind

from navplan.core.files import write_atomic
from navplan.core.provenance import command_line, git_commit, utc_now


def parse_setting(text: str) -> dict:
    try:
        got = {k: float(v) for k, v in (p.split("=") for p in text.split(","))}
    except ValueError:
        raise SystemExit(f"error: a setting is l2=X,floors_weight=Y,blind_weight=Z, not {text!r}")
    if set(got) != {"l2", "floors_weight", "blind_weight"}:
        raise SystemExit(f"error: a setting names l2, floors_weight and blind_weight: {text!r}")
    return got


def right_per_request(rows, blind, folds, s) -> dict[str, int]:
    fold, chosen, _ = held_out(rows, folds, s["l2"], s["floors_weight"], blind,
                               s["blind_weight"])
    out = {f"{r['set']}:{r['id']}": int(r["gold"][c]) for r, c in zip(rows, chosen)}
    new = NewBuildings(rows, blind, s["l2"], s["floors_weight"], s["blind_weight"])
    for name in blind:
        for r in new.answered(name):
            out[f"new:{name}:{r['id']}"] = int(r["gold"][r["chosen"]])
    return out


def paired(a, b, keys, rounds: int = 2000, seed: int = 0) -> dict:
    d = [b[k] - a[k] for k in keys]
    rng = random.Random(seed)
    n = len(d)
    boots = sorted(100 * sum(d[rng.randrange(n)] for _ in range(n)) / n for _ in range(rounds))
    return {"n": n, "a": 100 * sum(a[k] for k in keys) / n, "b": 100 * sum(b[k] for k in keys) / n,
            "b_minus_a": 100 * sum(d) / n,
            "interval_95": [boots[int(0.025 * rounds)], boots[int(0.975 * rounds) - 1]]}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--a", required=True, type=parse_setting)
    ap.add_argument("--b", required=True, type=parse_setting)
    ap.add_argument("--features", default="runs/rerank/features.json",
                    help="the candidates scripts/fit_rerank.py collected")
    ap.add_argument("--blind", default=BLIND_ANSWERS)
    ap.add_argument("--folds", type=int, default=5)
    ap.add_argument("--json")
    args = ap.parse_args(argv)
    path = Path(args.features)
    if not path.is_file():
        raise SystemExit(f"error: {path} not found: run python scripts/fit_rerank.py first")
    rows = json.loads(path.read_text())["rows"]
    blind = load_blind(args.blind)
    a = right_per_request(rows, blind, args.folds, args.a)
    b = right_per_request(rows, blind, args.folds, args.b)
    out = {"command": command_line("python scripts/rerank_verdict.py", argv),
           "commit": git_commit(), "date": utc_now(), "a": args.a, "b": args.b,
           "graphs": "dataset dev: layout rebuilt, leak-free; floors: data/floors layout maps; "
                     "new buildings: the held-out floors sets' candidates as measured",
           "verdicts": {}}
    for part, prefix in (("dataset dev", "dataset:"), ("floors dev", "floors:"),
                         ("new buildings", "new:")):
        keys = [k for k in a if k.startswith(prefix)]
        v = paired(a, b, keys)
        out["verdicts"][part] = v
        print(f"{part:14s} n {v['n']:5d}  a {v['a']:.2f}  b {v['b']:.2f}  b - a "
              f"{v['b_minus_a']:+.2f} [{v['interval_95'][0]:+.2f}, {v['interval_95'][1]:+.2f}]")
    if args.json:
        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        write_atomic(args.json, json.dumps(out, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
