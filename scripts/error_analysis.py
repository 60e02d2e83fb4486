"""What kind of errors a prediction file makes: how many exact-match errors differ from the gold
plan only in how many `cf` steps a run has, and how often the plan is right once every `cf` is
dropped (the corridor-geometry issue's analysis).

    python scripts/error_analysis.py --gold ../shared/zang2018/test.answer \
        --pred results/layout/predictions/layout-multihead-s1-masked-test.txt

``--instructions FILE`` (the split's .instruction file) adds exact match by the counting words an
instruction uses (ordinals, "next", "last", cardinal counts such as "pass two doors"): how much
a lever on one kind of words could gain at most is its share times its errors.
"""
from __future__ import annotations

import argparse
import re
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


# Counting words, matched on the lower-cased instruction (an instruction may be in several).
WORD_KINDS = {
    "ordinal (first, 2nd, ...)": r"\b(first|second|third|fourth|fifth|sixth|1st|2nd|3rd|4th|5th)\b",
    "cardinal count (pass two doors)": r"\b(pass|past|skip|go by|walk by)\s+(the\s+)?"
                                       r"(one|two|three|four|five|\d)\s+(doors?|rooms?|offices?)\b",
    "next": r"\bnext\b",
    "last / final": r"\b(last|final)\b",
    "end of": r"\bend of\b",
}


def by_words(instructions, gold_lines, pred_lines) -> dict:
    """Per kind of counting words: how many instructions use them, and their exact match."""
    rows = {}
    for kind, pattern in WORD_KINDS.items():
        hits = [g.split()[1::2] == p.split()
                for text, g, p in zip(instructions, gold_lines, pred_lines)
                if re.search(pattern, text.lower())]
        rows[kind] = {"instructions": len(hits), "share": 100 * len(hits) / len(gold_lines),
                      "exact": 100 * sum(hits) / max(len(hits), 1)}
    return rows


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--gold", required=True, help="the split's .answer file")
    ap.add_argument("--pred", required=True, nargs="+", help="prediction files (behaviors a line)")
    ap.add_argument("--instructions", help="the split's .instruction file: exact match by the "
                                           "counting words the instructions use")
    args = ap.parse_args(argv)
    gold = open(args.gold).read().splitlines()
    instructions = open(args.instructions).read().splitlines() if args.instructions else None
    if instructions is not None and len(instructions) != len(gold):
        print(f"{args.instructions}: {len(instructions)} lines, {args.gold} has {len(gold)}",
              file=sys.stderr)
        return 2
    for path in args.pred:
        pred = open(path).read().splitlines()
        if len(pred) != len(gold):
            print(f"{path}: {len(pred)} lines, {args.gold} has {len(gold)}", file=sys.stderr)
            return 2
        r = analyse(gold, pred)
        print(f"{path}: exact {r['exact']:.2f}%; {r['errors']} errors, {r['errors_only_cf_counts']} "
              f"({r['share_of_errors_only_cf_counts']:.1f}%) only in cf counts; right without "
              f"cf: {r['right_without_cf']:.1f}%")
        for kind, w in (by_words(instructions, gold, pred) if instructions else {}).items():
            print(f"  {kind}: {w['instructions']} instructions ({w['share']:.1f}%), exact "
                  f"{w['exact']:.1f}%")
    return 0


if __name__ == "__main__":
    sys.exit(main())
