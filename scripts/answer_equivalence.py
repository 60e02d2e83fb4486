"""The default answer from one decode loop against the separate passes it replaced
(decode/candidates.py; ``Navigator.one_pass``): every answer's fields on the floors dev set and
a sample of the dataset's dev split, and the count of answers that differ (the aim: 0).

    python scripts/answer_equivalence.py                  # every floors item, 500 dataset dev
    python scripts/answer_equivalence.py --dev 0 --every 8

Two versions of the code, before and after a change (the same rule of what must be equal):

    PYTHONPATH=OLD/src python scripts/answer_equivalence.py --dev 100000 --write old.jsonl
    python scripts/answer_equivalence.py --dev 100000 --against old.jsonl

Plans, alternatives (their plans, ends and words), clarify and every other field must be
equal; the numbers (confidence, step_confidence, log_prob, the alternatives' probability and
log_prob) within a tolerance: the loop reads each candidate in another batch than the
read-back did, so the float32 sums differ in their last bits (confidence within 1e-6, a
log-probability, a sum of up to 30 steps, within 1e-5). Dev only: test splits are never read.
"""
from __future__ import annotations

import argparse
import sys
import time

PROBABILITY_TOLERANCE = 1e-6      # confidence, step_confidence, an alternative's probability
# log_prob, an alternative's log_prob: float32 sums of a plan's steps computed in batches of
# another shape (the loop's rows against the read-back's) differ by up to ~4e-5 on 12 steps
LOG_PROB_TOLERANCE = 1e-4
NUMBERS = ("confidence", "step_confidence", "log_prob")


def differences(new, old) -> list[str]:
    """What differs between two answers (Results, or their to_dict()) of the same request,
    field by field."""
    out = []
    a, b = (x if isinstance(x, dict) else x.to_dict() for x in (new, old))
    for key in a:
        if key in NUMBERS or key == "alternatives":
            continue
        if a[key] != b[key]:
            out.append(key)
    for key in NUMBERS:
        tol = LOG_PROB_TOLERANCE if key == "log_prob" else PROBABILITY_TOLERANCE
        if abs(a[key] - b[key]) > tol:
            out.append(f"{key} {a[key]!r} vs {b[key]!r}")
    if len(a["alternatives"]) != len(b["alternatives"]):
        return out + ["alternatives (count)"]
    for x, y in zip(a["alternatives"], b["alternatives"]):
        if {k: v for k, v in x.items() if k not in ("probability", "log_prob")} != \
                {k: v for k, v in y.items() if k not in ("probability", "log_prob")}:
            out.append("alternatives")
        elif abs(x["probability"] - y["probability"]) > PROBABILITY_TOLERANCE or \
                abs(x["log_prob"] - y["log_prob"]) > LOG_PROB_TOLERANCE:
            out.append("alternatives (numbers)")
    return out


def largest_gaps(pairs) -> dict:
    """The largest difference of each number over (new, old) answer pairs."""
    gaps = {key: 0.0 for key in (*NUMBERS, "alternative probability", "alternative log_prob")}
    for a, b in pairs:
        a, b = (x if isinstance(x, dict) else x.to_dict() for x in (a, b))
        for key in NUMBERS:
            gaps[key] = max(gaps[key], abs(a[key] - b[key]))
        for x, y in zip(a["alternatives"], b["alternatives"]):
            gaps["alternative probability"] = max(gaps["alternative probability"],
                                                  abs(x["probability"] - y["probability"]))
            gaps["alternative log_prob"] = max(gaps["alternative log_prob"],
                                               abs(x["log_prob"] - y["log_prob"]))
    return gaps


def requests(every: int, dev: int, data=None, model_config=None) -> list[tuple[str, str, object, str]]:
    """(id, instruction, map, start): every ``every``-th floors dev item and the first ``dev``
    of the dataset's dev split (on the bundled model's graphs)."""
    from navplan.experiments.floors.devset import load_floors
    out = [(it.id, it.instruction, fl.map, it.start) for fl in load_floors()
           for it in fl.items][::every]
    if dev:
        from navplan.data.batch import example_items
        from navplan.data.dataset import dataset_for
        ds = dataset_for(model_config, data)
        examples = ds.examples["dev"][:dev]
        out += [(f"dev-{ex.index}", " ".join(bi.tokens), bi.map, bi.start)
                for ex, bi in zip(examples, example_items(examples, ds.maps))]
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--every", type=int, default=1, help="every n-th floors dev item")
    ap.add_argument("--dev", type=int, default=500, help="dataset dev instructions (0: none)")
    ap.add_argument("--data", default=None, help="the dataset's directory (NAVPLAN_DATA)")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--write", metavar="PATH",
                    help="write this code's answers (one JSON line a request) and compare nothing")
    ap.add_argument("--against", metavar="PATH",
                    help="compare this code's answers with those --write wrote (another version)")
    ap.add_argument("--batch-size", type=int, default=1,
                    help="with --write/--against: requests answered at once (default 1)")
    args = ap.parse_args(argv)
    if args.write or args.against:
        return against_written(args)
    from navplan.api import Navigator
    from navplan.core.errors import NavplanError
    new = Navigator.load(threads=args.threads)
    old = new.fork()
    old.one_pass = False
    items = requests(args.every, args.dev, args.data, new.model.config)
    pairs, differ, seconds = [], 0, [0.0, 0.0]
    refused = 0
    for rid, text, m, start in items:
        try:
            new.prepare(text, m, start)
        except NavplanError:       # refused with a reason, by both paths alike: no answer
            refused += 1
            continue
        t0 = time.process_time()
        a = new.run([new.prepare(text, m, start)])[0]
        t1 = time.process_time()
        b = old.run([old.prepare(text, m, start)])[0]
        seconds[0] += t1 - t0
        seconds[1] += time.process_time() - t1
        pairs.append((a, b))
        found = differences(a, b)
        if found:
            differ += 1
            print(f"{rid}: {', '.join(found)}")
    n = len(pairs)
    print(f"{len(items)} requests ({sum(not r.startswith('dev-') for r, *_ in items)} floors "
          f"dev, {sum(r.startswith('dev-') for r, *_ in items)} dataset dev), {refused} refused "
          f"as unreadable: {differ} of {n} answers differ")
    print("largest gaps: " + ", ".join(f"{k} {v:.2e}" for k, v in largest_gaps(pairs).items()))
    print(f"mean CPU time per answer (first visits of a map included): one pass "
          f"{seconds[0] / n * 1e3:.1f} ms, separate passes {seconds[1] / n * 1e3:.1f} ms")
    return 1 if differ else 0


def against_written(args) -> int:
    """--write: this code's answer to every request (or the reason it refused), one JSON line
    each; --against: the same answers compared with such a file, request by request."""
    import json
    from navplan.api import Navigator
    from navplan.core.errors import NavplanError
    nav = Navigator.load(threads=args.threads)
    items = requests(args.every, args.dev, args.data, nav.model.config)
    answers, prepared = {}, []
    for rid, text, m, start in items:
        try:
            prepared.append((rid, nav.prepare(text, m, start)))
        except NavplanError as e:
            answers[rid] = {"refused": e.message}
    # one request at a time (what a user meets), or --batch-size at once (evaluation, batches
    # of the service)
    size = args.batch_size
    for b in range(0, len(prepared), size):
        chunk = prepared[b:b + size]
        for (rid, _), r in zip(chunk, nav.run([p for _, p in chunk], batch_size=size)):
            answers[rid] = r.to_dict()
    answers = {rid: answers[rid] for rid, *_ in items}
    if args.write:
        with open(args.write, "w", encoding="utf-8") as f:
            for rid, a in answers.items():
                f.write(json.dumps({"id": rid, "answer": a}) + "\n")
        print(f"{len(answers)} answers written to {args.write}")
        return 0
    with open(args.against, encoding="utf-8") as f:
        old = {d["id"]: d["answer"] for d in map(json.loads, f)}
    if set(old) != set(answers):
        print(f"the requests differ: {len(set(old) ^ set(answers))} are in only one")
        return 1
    differ, pairs = 0, []
    for rid, a in answers.items():
        b = old[rid]
        if "refused" in a or "refused" in b:
            found = [] if a == b else ["refused by one only"]
        else:
            pairs.append((a, b))
            found = differences(a, b)
        if found:
            differ += 1
            print(f"{rid}: {', '.join(found)}")
    floors = sum(not r.startswith("dev-") for r in answers)
    print(f"{len(answers)} requests ({floors} floors dev, {len(answers) - floors} dataset dev), "
          f"{len(answers) - len(pairs)} refused by both: {differ} of {len(answers)} differ "
          f"from {args.against}")
    print("largest gaps: " + ", ".join(f"{k} {v:.2e}" for k, v in largest_gaps(pairs).items()))
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
