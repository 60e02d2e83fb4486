"""What kind of errors a prediction file makes: how many exact-match errors differ from the gold
plan only in how many `cf` steps a run has, and how often the plan is right once every `cf` is
dropped (the corridor-geometry issue's analysis).

    python scripts/error_analysis.py --gold ../shared/zang2018/test.answer \
        --pred results/layout/predictions/layout-multihead-s1-masked-test.txt
"""
from __future__ import annotations

import argparse
import sys
from itertools import groupby


def skeleton(behaviors):
    return [b for b in behaviors if b != "cf"]


def cf_runs(behaviors):
    """The behaviors with each run of cf collapsed to one token: what is left when only counts
    differ."""
    return [k for k, _ in groupby(behaviors)]


def analyse(gold_lines, pred_lines) -> dict:
    n = err = cf_only = skel_ok = 0
    for g, p in zip(gold_lines, pred_lines):
        gold, pred = g.split()[1::2], p.split()
        n += 1
        skel_ok += skeleton(gold) == skeleton(pred)
        if gold != pred:
            err += 1
            cf_only += cf_runs(gold) == cf_runs(pred)
    return {"examples": n, "exact": 100 * (n - err) / n, "errors": err,
            "errors_only_cf_counts": cf_only,
            "share_of_errors_only_cf_counts": 100 * cf_only / max(err, 1),
            "right_without_cf": 100 * skel_ok / n}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--gold", required=True, help="the split's .answer file")
    ap.add_argument("--pred", required=True, nargs="+", help="prediction files (behaviors a line)")
    args = ap.parse_args(argv)
    gold = open(args.gold).read().splitlines()
    for path in args.pred:
        pred = open(path).read().splitlines()
        if len(pred) != len(gold):
            print(f"{path}: {len(pred)} lines, {args.gold} has {len(gold)}", file=sys.stderr)
            return 2
        r = analyse(gold, pred)
        print(f"{path}: exact {r['exact']:.2f}%; {r['errors']} errors, {r['errors_only_cf_counts']} "
              f"({r['share_of_errors_only_cf_counts']:.1f}%) only in cf counts; right without "
              f"cf: {r['right_without_cf']:.1f}%")
    return 0


if __name__ == "__main__":
    sys.exit(main())
