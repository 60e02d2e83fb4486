"""Is one system's exact match above another's by more than noise, from prediction files alone?

`navplan reproduce` runs this test when it trains both models itself; this script runs the same
test (navplan.experiments.metrics.paired_gap: each system's per-example score is its mean over seeds, then a
95% paired bootstrap over examples and a paired sign-flip p-value) on committed prediction files,
e.g. the 60-epoch multi-head seeds of results/layout-final against the 30-epoch baseline seeds of
results/layout-dev-chosen, which were not retrained.

    python scripts/paired_test.py --gold ../shared/zang2018/test.answer \
        --better results/layout-final/predictions/layout-multihead-s{1,2}-masked-test.txt \
        --worse results/layout-dev-chosen/predictions/layout-baseline-s{1,2,3}-masked-test.txt
"""
from __future__ import annotations

import argparse
import json
import sys

from navplan.core.errors import NavplanError
from navplan.experiments.metrics import paired_gap


def exact(gold_path: str, pred_path: str) -> list[float]:
    gold = open(gold_path).read().splitlines()
    pred = open(pred_path).read().splitlines()
    if len(pred) != len(gold):
        raise NavplanError(f"{len(pred)} plans, but {gold_path} has {len(gold)} lines",
                           file=pred_path)
    return [float(g.split()[1::2] == p.split()) for g, p in zip(gold, pred)]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--gold", required=True, help="the split's .answer file")
    ap.add_argument("--better", nargs="+", required=True, help="system A: one file a seed")
    ap.add_argument("--worse", nargs="+", required=True, help="system B: one file a seed")
    ap.add_argument("--json", action="store_true", help="print the result as JSON")
    args = ap.parse_args(argv)
    try:
        a = [exact(args.gold, p) for p in args.better]
        b = [exact(args.gold, p) for p in args.worse]
        test = paired_gap(a, b)
    except (OSError, NavplanError) as e:
        print(f"paired_test.py: {e}", file=sys.stderr)
        return 2
    test["better_M@0_per_seed"] = [100 * sum(x) / len(x) for x in a]
    test["worse_M@0_per_seed"] = [100 * sum(x) / len(x) for x in b]
    if args.json:
        print(json.dumps(test))
    else:
        print(f"gap {test['gap']:+.2f} M@0, 95% CI [{test['ci95'][0]:+.2f}, {test['ci95'][1]:+.2f}], "
              f"p = {test['p']:.4f}; A seeds {', '.join(f'{x:.2f}' for x in test['better_M@0_per_seed'])}; "
              f"B seeds {', '.join(f'{x:.2f}' for x in test['worse_M@0_per_seed'])}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
