"""What kind of errors a prediction file makes: how many exact-match errors differ from the gold
plan only in how many `cf` steps there are between its other behaviors (a *cf-only error*: the
plan is the gold plan once every `cf` is removed from both, but not with them), and how often
the plan is right once every `cf` is dropped.

    python scripts/error_analysis.py --gold ../shared/zang2018/test.answer \
        --pred results/layout/predictions/layout-multihead-s1-masked-test.txt

``--instructions FILE`` (the split's .instruction file) adds exact match by the kind of words an
instruction uses (a room's name, a landmark, ordinals, "next", "last", cardinal counts such as
"pass two doors", or none of these): how much a lever on one kind of words could gain at most
is its share times its errors.
"""
from __future__ import annotations

import argparse
import re
import sys


def skeleton(behaviors):
    return [b for b in behaviors if b != "cf"]


def cf_only_error(gold, pred) -> bool:
    """The one definition: a wrong plan that is right once every ``cf`` is removed from both."""
    return gold != pred and skeleton(gold) == skeleton(pred)


def analyse(gold_lines, pred_lines) -> dict:
    n = err = cf_only = skel_ok = 0
    for g, p in zip(gold_lines, pred_lines):
        gold, pred = g.split()[1::2], p.split()
        n += 1
        skel_ok += skeleton(gold) == skeleton(pred)
        err += gold != pred
        cf_only += cf_only_error(gold, pred)
    return {"examples": n, "exact": 100 * (n - err) / n, "errors": err,
            "errors_only_cf_counts": cf_only,
            "share_of_errors_only_cf_counts": 100 * cf_only / max(err, 1),
            "right_without_cf": 100 * skel_ok / n}


# Kinds of words, matched on the lower-cased instruction (an instruction may be in several).
LANDMARK_WORDS = ("bed", "bike", "book", "bookshelf", "chair", "clock", "computer", "dustbin",
                  "fridge", "lamp", "locker", "photo", "printer", "shelf", "shoes", "sink", "sofa",
                  "table", "tv", "vase", "window", "couch", "television", "plant", "picture")
WORD_KINDS = {
    "a room's name (office 10, room #3, the kitchen)":
        r"\b(office|room|lab|kitchen|bathroom)\s*-?\s*(#|number|no\.?)?\s*\d+\b"
        r"|\bthe (kitchen|bathroom|restroom)\b",
    "a landmark (window, printer, ...)": r"\b(" + "|".join(LANDMARK_WORDS) + r")s?\b",
    "ordinal (first, 2nd, ...)": r"\b(first|second|third|fourth|fifth|sixth|1st|2nd|3rd|4th|5th)\b",
    "cardinal count (pass two doors)": r"\b(pass|past|skip|go by|walk by)\s+(the\s+)?"
                                       r"(one|two|three|four|five|\d)\s+(doors?|rooms?|offices?)\b",
    "next": r"\bnext\b",
    "last / final": r"\b(last|final)\b",
    "end of": r"\bend of\b",
}


def by_words(instructions, gold_lines, pred_lines) -> dict:
    """Per kind of words: how many instructions use them, and their exact match; "none of
    these" is the instructions that use no kind."""
    rows, some = {}, set()
    for kind, pattern in WORD_KINDS.items():
        idx = [i for i, text in enumerate(instructions) if re.search(pattern, text.lower())]
        some.update(idx)
        rows[kind] = idx
    rows["none of these"] = [i for i in range(len(instructions)) if i not in some]
    out = {}
    for kind, idx in rows.items():
        hits = [gold_lines[i].split()[1::2] == pred_lines[i].split() for i in idx]
        out[kind] = {"instructions": len(hits), "share": 100 * len(hits) / len(gold_lines),
                     "exact": 100 * sum(hits) / max(len(hits), 1)}
    return out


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
