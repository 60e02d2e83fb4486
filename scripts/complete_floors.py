"""Complete floors for training, in figures and samples, for a reader to judge:

    python scripts/complete_floors.py [--generated 3000] [--samples 6] [--seed 1] [--out FILE]

1. How the train writers count (navplan.data.counting.writer_rates) and how often the
   rebuilt graph's count equals their ordinal.
2. Counterfactual maps (navplan.data.complete): how many train examples each transform
   applies to, and, on the instructions that count their goal ("the second door on the
   left"), how often the map's count equals the words' with the transform alone, without and
   with the rules that guard the count; "the last door" instructions, whose goal must stay the
   last door, with doors past the goal added without and with the guard.
3. The phrase fragments mined from train (navplan.data.phrases) and the writers' rates.
4. Generated walks (navplan.data.generate): sizes, behaviors, and the same counting figures
   as train's.
5. Samples of both: instruction, plan, map before and after.

Reads train only (dev and test are never looked at). Takes a few minutes on one core
(results/complete-floors.txt is its output).
"""
from __future__ import annotations

import argparse
import random
import statistics
import sys
from collections import Counter
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "src"))

from navplan.data.complete import TRANSFORMS, Words, counterfactual, known_ids  # noqa: E402
from navplan.data.counting import (doors_on, goal_count, goal_ordinal, ordinals,  # noqa: E402
                                   relative, walk_layout, writer_rates)
from navplan.data.dataset import load_dataset  # noqa: E402
from navplan.data.generate import WRITER_RATES, generated_examples, take  # noqa: E402
from navplan.data.phrases import PhraseBank  # noqa: E402
from navplan.maps.layoutdoc import layout_doc_from_map  # noqa: E402


def pct(a, b) -> str:
    return f"{100 * a / max(1, b):.1f}%"


def summary(m) -> str:
    lay = layout_doc_from_map(m).layout
    halls = sum(j.kind == "hall" for j in lay.junctions)
    return (f"{len(lay.corridors)} corridors, {sum(c.length + 1 for c in lay.corridors.values())} "
            f"slots, {len(lay.doors)} doors, {len(lay.junctions) - halls} junctions, {halls} hall "
            f"links, {len(m.triplets)} triplets")


def is_last(m, ex) -> bool | None:
    """Is the goal the last door on its side of the corridor ahead? None if not a door goal."""
    w = walk_layout(layout_doc_from_map(m).layout, ex.start, ex.behaviors, m)
    if w is None or ex.behaviors[-1] not in ("iol", "ior"):
        return None
    st = w.stretches()[-1]
    side = w.travel_side(st, 1 if ex.behaviors[-1] == "ior" else 0)
    cor = w.layout.corridors[st.corridor]
    up = cor.direction == st.heading
    ahead = range(st.slots[-1] + 1, cor.length + 1) if up else range(st.slots[-1] - 1, -1, -1)
    return not any(doors_on(w.layout, st.corridor, s, side) for s in ahead)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--generated", type=int, default=3000)
    ap.add_argument("--samples", type=int, default=6)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", type=Path)
    args = ap.parse_args(argv)
    lines: list[str] = []

    def say(s=""):
        print(s)
        lines.append(s)

    train = load_dataset(splits=("train",)).examples["train"]
    graphs = {id(e.graph): e.graph for e in train}
    known = known_ids(graphs.values())
    docs = {k: layout_doc_from_map(g) for k, g in graphs.items()}

    say("# Complete floors: figures on train (leak-free layout graphs)")
    say()
    say("## 1. How the writers count")
    rates = writer_rates(train)
    say(f"goal ordinals on walks whose counted slots all have a door on the side: "
        f"{rates['ordinals']}; the rule's count = N: {100 * rates['agree']:.1f}%")
    say(f"after leaving a room, door across present: {rates['after_room_n']} writers, "
        f"{100 * rates['after_room_counts_across']:.1f}% count it (rule: not)")
    say(f"after a turn or hall, door at the first slot: {rates['after_turn_n']} writers, "
        f"{100 * rates['after_turn_skips_first']:.1f}% skip it (rule: count)")
    say(f"others, N minus the rule's count: {rates['off_by']}")
    say(f"kept for the generator (navplan.data.generate.WRITER_RATES): {WRITER_RATES}")

    say()
    say("## 2. Counterfactual maps")
    def plain_n(e):
        o = goal_ordinal(e.tokens, e.behaviors)
        return None if o is None or relative(e.tokens, o) else o.n

    counted = [e for e in train if plain_n(e) is not None]
    nexts = [e for e in train if plain_n(e) is None and Words.of(e.tokens, e.behaviors).goal_n]
    lasts = [e for e in train if e.behaviors[-1] in ("iol", "ior") and any(
        a == "last" and b in ("door", "room", "doorway", "office")
        for a, b in zip(e.tokens, e.tokens[1:]))]
    say(f"train examples {len(train)}; counting their goal from the corridor's entry "
        f"{len(counted)}; saying 'the next door' {len(nexts)}; saying 'last' {len(lasts)}")
    applied = Counter()
    made = 0
    for i, e in enumerate(train):
        r = counterfactual(e, e.graph, random.Random(args.seed * 7919 + i), known,
                           doc=docs[id(e.graph)])
        if r is not None:
            made += 1
            applied.update({k for k in r.edits})
    say(f"all transforms, guarded: a map made for {made} ({pct(made, len(train))}); each "
        "applied to:")
    for t in ("counted",) + TRANSFORMS:
        say(f"  {t:10s} {applied[t]:5d} ({pct(applied[t], len(train))})")
    say()
    say("count = the words' N, on the examples that count their goal:")
    say("  transform   unguarded   guarded   (guarded: 'counted' off, so only the rules act)")
    for t in ("(none)",) + TRANSFORMS:
        row = []
        for guard in (False, True):
            agree = n = 0
            for i, e in enumerate(counted):
                r = counterfactual(e, e.graph, random.Random(i), known,
                                   transforms=() if t == "(none)" else (t,), fill_counted=False,
                                   doc=docs[id(e.graph)], guard=guard)
                if r is None:
                    continue
                w = walk_layout(layout_doc_from_map(r.graph).layout, e.start, e.behaviors, r.graph)
                n += 1
                agree += goal_count(w)[0] == plain_n(e)
            row.append(pct(agree, n))
        say(f"  {t:10s} {row[0]:>9s} {row[1]:>9s}")
    for label, group, want in (("ordinals", counted, plain_n),
                               ("'next' = first", nexts, lambda e: 1)):
        agree = n = before = 0
        for i, e in enumerate(group):
            r = counterfactual(e, e.graph, random.Random(i), known, doc=docs[id(e.graph)])
            if r is not None:
                w = walk_layout(layout_doc_from_map(r.graph).layout, e.start, e.behaviors,
                                r.graph)
                w0 = walk_layout(docs[id(e.graph)].layout, e.start, e.behaviors, e.graph)
                n += 1
                agree += goal_count(w)[0] == want(e)
                before += goal_count(w0)[0] == want(e)
        say(f"  {label}: rebuilt map {pct(before, n)}, all transforms with 'counted' (doors "
            f"where the words count, only as they say) {pct(agree, n)} of {n}")
    say()
    say("'last' instructions whose goal is the last door on its side ahead:")
    for label, guard, ts in (("rebuilt map", True, ()), ("past_goal unguarded", False,
                                                         ("past_goal",)),
                             ("past_goal guarded", True, ("past_goal",))):
        yes = n = 0
        for i, e in enumerate(lasts):
            r = counterfactual(e, e.graph, random.Random(i), known, transforms=ts,
                               fill_counted=False, doc=docs[id(e.graph)], guard=guard)
            if r is None:
                continue
            v = is_last(r.graph, e)
            if v is not None:
                n += 1
                yes += v
        say(f"  {label:22s} {pct(yes, n)} of {n}")

    say()
    say("## 3. Phrase fragments mined from train")
    bank = PhraseBank.mine(train)
    say(f"instructions giving fragments: {bank.aligned} of {bank.seen}; writers' rates "
        + ", ".join(f"{k} {100 * v:.1f}%" for k, v in bank.rates.items()))
    for (move, situation), c in sorted(bank.fragments.items(),
                                       key=lambda kv: -sum(kv[1].values()))[:14]:
        top = "; ".join(f"{t!r} {k}" for t, k in c.most_common(3))
        say(f"  {move:8s} {situation:18s} {sum(c.values()):5d} clauses, {len(c):4d} forms: {top}")

    say()
    say("## 4. Generated walks")
    gen = take(generated_examples(args.seed, bank, known), args.generated)
    floors = {id(e.graph): e.graph for e in gen}
    say(f"{len(gen)} walks on {len(floors)} floors; behaviors a plan mean "
        f"{statistics.mean(len(e.behaviors) for e in gen):.2f} (train "
        f"{statistics.mean(len(e.behaviors) for e in train):.2f}); triplets a map mean "
        f"{statistics.mean(len(g.triplets) for g in floors.values()):.0f} (train "
        f"{statistics.mean(len(g.triplets) for g in graphs.values()):.0f})")
    bg = Counter(b for e in gen for b in e.behaviors)
    bt = Counter(b for e in train for b in e.behaviors)
    say("behaviors, generated / train: " + ", ".join(
        f"{b} {pct(bg[b], sum(bg.values()))}/{pct(bt[b], sum(bt.values()))}" for b, _ in
        bt.most_common()))
    grates = writer_rates(gen)
    say(f"counting: ordinals {grates['ordinals']}, rule = N {100 * grates['agree']:.1f}%, "
        f"after a room count the door across {100 * grates['after_room_counts_across']:.1f}%, "
        f"after a turn skip the first {100 * grates['after_turn_skips_first']:.1f}%")
    gbank = PhraseBank.mine(gen)
    say("naming, generated / train: " + ", ".join(
        f"{k} {100 * gbank.rates[k]:.1f}%/{100 * bank.rates[k]:.1f}%" for k in bank.rates))
    unseen = sum(any(int(n.split("-")[1]) >= 28 for n in e.plan[0::2] if n[0] != "C")
                 for e in gen)
    with_ordinal = {name: pct(sum(bool(ordinals(e.tokens)) for e in exs), len(exs))
                    for name, exs in (("generated", gen), ("train", train))}
    say(f"walks naming an id past the dataset's office range (O-28 ...): {pct(unseen, len(gen))};"
        f" instructions with an ordinal: {with_ordinal['generated']} (train "
        f"{with_ordinal['train']})")

    say()
    say("## 5. Samples")
    rng = random.Random(args.seed)
    say("### counterfactual (the words and plan are train's)")
    for e in rng.sample(train, args.samples):
        r = counterfactual(e, e.graph, random.Random(e.index), known, doc=docs[id(e.graph)])
        say(f"- {e.instruction}")
        say(f"  plan: {' '.join(e.plan)}")
        say(f"  map:  {summary(e.graph)}")
        if r is None:
            say("  (no counterfactual: the plan cannot be walked on its layout)")
        else:
            say(f"  now:  {summary(r.graph)}; edits {dict(r.edits)}")
    say("### generated")
    for e in rng.sample(gen, args.samples * 2):
        say(f"- {e.instruction}")
        say(f"  plan: {' '.join(e.plan)}")
        say(f"  map:  {summary(e.graph)}")
    if args.out:
        args.out.write_text("\n".join(lines) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
