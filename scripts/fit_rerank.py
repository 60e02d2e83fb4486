"""Fit the routes decoder's reranker (navplan.decode.rerank) on dev, cross-validated, and write
its weights (src/navplan/bundled/rerank.json by default).

The candidates and their features come from one model (the bundled one by default) on two dev
sets: the dataset's dev split (its layout-rebuilt, leak-free graphs, as the model was trained)
and the floors dev set (data/floors). The weights are a conditional logit over each request's
candidates with an L2 penalty; the penalty and the floors' weight are chosen by
cross-validation (the dataset's dev in 5 folds, the floors building by building, so no fold
scores a building it was fitted on), and the final weights are fitted on all of dev. The
held-out floors sets' answers as they were measured (below) join the fit with a weight of
their own, chosen with the others: the setting chosen has the best mean of the dataset's dev
and those answers, each set scored by weights fitted without its buildings. Beside
them: the confidence of a request that only names a place (how often the route there was the
gold plan on dev) and the clarify margin with the best F1 on the held-out answers. The
calibration figures (ECE, AUROC, wrong answers at >= 0.8, with 95% bootstrap intervals) are of
the held-out answers, as the decoder gives them. Test splits are never read.

The confidence of drawn maps (navplan.decode.rerank.calibrated) is fitted on what a user of a
new building gets: the held-out floors sets' answers as each was measured, once, before its
words joined the dev set (replayed by scripts/replay_blind.py into
results/floors-check*/answers.json). The floors dev set cannot teach it: the route reader
was written on those floors, so there it is right more often than on a building it has never
seen. Each set's answers are this reranker's, fitted without that set's buildings; the
confidence model's penalty is chosen set by set (fitted on the other sets, scored on the one
left out), and it is kept where it predicts the left-out sets better than the reranker's own
probability.

    python scripts/fit_rerank.py                       # collect, cross-validate, write
    python scripts/fit_rerank.py --out /tmp/rerank.json --folds 5
"""
from __future__ import annotations

import argparse
import hashlib
import json
import math
import random
import subprocess
import sys
import time
from collections import defaultdict
from pathlib import Path

import torch

from navplan.api import Navigator
from navplan.core.paths import RERANK_WEIGHTS
from navplan.core.provenance import command_line, git_commit, repo_path, utc_now, worktree_dirty
from navplan.data.batch import BatchItem, example_items, make_batch
from navplan.data.dataset import dataset_for
from navplan.decode import encode
from navplan.decode.dispatch import beam_nbest, greedy_decode
from navplan.decode.rerank import (CONFIDENCE_FEATURES, FEATURES, MODEL_CANDIDATES, calibrated,
                                   confidence_features, destination_probabilities,
                                   gather_candidates, route_searches)
from navplan.experiments.floors.devset import DEFAULT_FLOORS, load_floors
from navplan.translate.calibration import choose_margin, clarify_scores
from navplan.translate.request import instruction_tokens

L2S = (0.001, 0.01, 0.1, 1.0)
FLOOR_WEIGHTS = (1.0, 3.0, 10.0)
BLIND_WEIGHTS = (0.0, 3.0, 10.0, 30.0)
CONFIDENCE_L2S = (0.001, 0.01, 0.1)
BLIND_ANSWERS = "results/floors-check*/answers.json"


def collect(nav, items, progress: str) -> list[dict]:
    """Per item (tokens, map, start, gold, group): its candidates' features and which is gold."""
    out = []
    model = nav.model
    by_map = defaultdict(list)
    for it in items:
        by_map[id(it["map"])].append(it)
    done, total, t0 = 0, len(items), time.time()
    for group in by_map.values():
        for b in range(0, len(group), 64):
            chunk = group[b:b + 64]
            batch = make_batch([BatchItem(it["tokens"], it["map"], it["start"]) for it in chunk],
                               model.vocabs, device=nav.device)
            with torch.inference_mode():
                memory = encode(model, batch)
                greedy = greedy_decode(model, batch, masked=True, memory=memory)
                beams = beam_nbest(model, batch, MODEL_CANDIDATES, memory=memory)
                searches = route_searches(batch)
                cands = gather_candidates([model], batch, [memory], greedy, searches, beams)
            for it, cs, search in zip(chunk, cands, searches):
                out.append({"id": it["id"], "group": it["group"], "set": it["set"],
                            "destination": search is not None
                            and search.destination is not None,
                            "features": [c.features for c in cs],
                            "gold": [list(c.behaviors) == it["gold"] for c in cs],
                            "greedy": [c.greedy for c in cs],
                            "route_top": [c.route_rank == 0 for c in cs]})
            done += len(chunk)
            print(f"\r{progress}: {done}/{total} ({time.time() - t0:.0f} s)", end="",
                  file=sys.stderr)
    print(file=sys.stderr)
    return out


def fit(rows, l2: float, floor_weight: float, blind_weight: float = 0.0,
        iters: int = 100) -> list[float]:
    """The conditional logit's weights on ``rows`` (those with gold among the candidates): the
    dataset's answers weigh 1, the floors dev set's ``floor_weight``, the held-out sets' answers
    as measured ``blind_weight``."""
    weight = {"dataset": 1.0, "floors": floor_weight, "blind": blind_weight}
    rows = [r for r in rows if any(r["gold"]) and len(r["gold"]) > 1 and weight[r["set"]] > 0]
    width = max(len(r["gold"]) for r in rows)
    x = torch.zeros(len(rows), width, len(FEATURES), dtype=torch.float64)
    valid = torch.zeros(len(rows), width, dtype=torch.bool)
    for i, r in enumerate(rows):
        x[i, :len(r["gold"])] = torch.tensor(r["features"], dtype=torch.float64)
        valid[i, :len(r["gold"])] = True
    y = torch.tensor([r["gold"].index(True) for r in rows])
    wt = torch.tensor([weight[r["set"]] for r in rows], dtype=torch.float64)
    flat = x[valid]
    mean, std = flat.mean(0), flat.std(0).clamp_min(1e-6)
    z = (x - mean) / std
    w = torch.zeros(len(FEATURES), dtype=torch.float64, requires_grad=True)
    opt = torch.optim.LBFGS([w], max_iter=iters, line_search_fn="strong_wolfe")

    def closure():
        opt.zero_grad()
        scores = (z @ w).masked_fill(~valid, float("-inf"))
        nll = -torch.log_softmax(scores, 1).gather(1, y[:, None])[:, 0]
        loss = (wt * nll).sum() / wt.sum() + l2 * (w ** 2).sum()
        loss.backward()
        return loss

    opt.step(closure)
    # on the raw features: score = sum((f - mean) / std * w); the mean's share is the same
    # for every candidate of a request, so it cancels
    return (w.detach() / std).tolist()


def pick(r, w) -> int:
    scores = [sum(a * b for a, b in zip(w, f)) for f in r["features"]]
    return max(range(len(scores)), key=lambda i: (scores[i], -i))


def probabilities(r, w) -> list[float]:
    scores = [sum(a * b for a, b in zip(w, f)) for f in r["features"]]
    top = max(scores)
    e = [math.exp(x - top) for x in scores]
    return [v / sum(e) for v in e]


def answer(r, w, destination_confidence: float) -> tuple[int, list[float]]:
    """What the routes decoder answers (navplan.decode.rerank.rerank_decode): the chosen
    candidate and every candidate's probability; a request that only names a place is the
    route there, at the fitted confidence."""
    probs = probabilities(r, w)
    if r["destination"] and any(r["route_top"]):
        top = r["route_top"].index(True)
        return top, destination_probabilities(probs, top, destination_confidence)
    return pick(r, w), probs


def destination_confidence(rows) -> float:
    """How often the route to the place a request names was the gold plan (1 with none)."""
    dest = [r for r in rows if r["destination"] and any(r["route_top"])]
    return (sum(r["gold"][r["route_top"].index(True)] for r in dest) / len(dest)
            if dest else 1.0)


def auroc(pairs) -> float:
    """The chance that a right answer is more confident than a wrong one (ties half), from
    ranks (Mann-Whitney)."""
    order = sorted(range(len(pairs)), key=lambda i: pairs[i][0])
    ranks = [0.0] * len(pairs)
    i = 0
    while i < len(order):
        j = i
        while j + 1 < len(order) and pairs[order[j + 1]][0] == pairs[order[i]][0]:
            j += 1
        for t in range(i, j + 1):
            ranks[order[t]] = (i + j) / 2 + 1
        i = j + 1
    n_right = sum(ok for _, ok in pairs)
    n_wrong = len(pairs) - n_right
    if not n_right or not n_wrong:
        return float("nan")
    rank_sum = sum(rk for rk, (_, ok) in zip(ranks, pairs) if ok)
    return (rank_sum - n_right * (n_right + 1) / 2) / (n_right * n_wrong)


def reliability(pairs, bins: int = 10) -> dict:
    """Expected calibration error and the mean confidence against the accuracy, of
    (confidence, right) pairs, in equal-width bins; AUROC; the wrong answers at confidence
    >= 0.8, as a share of all answers."""
    n = len(pairs)
    ece = 0.0
    for b in range(bins):
        lo, hi = b / bins, (b + 1) / bins
        inside = [(c, ok) for c, ok in pairs if lo <= c < hi or (b == bins - 1 and c == 1.0)]
        if inside:
            conf = sum(c for c, _ in inside) / len(inside)
            acc = sum(ok for _, ok in inside) / len(inside)
            ece += len(inside) / n * abs(conf - acc)
    wrong = [c for c, ok in pairs if not ok]
    return {"ece": 100 * ece, "mean_confidence": 100 * sum(c for c, _ in pairs) / max(1, n),
            "accuracy": 100 * sum(ok for _, ok in pairs) / max(1, n), "auroc": auroc(pairs),
            "wrong_at_0.8": 100 * sum(c >= 0.8 for c in wrong) / max(1, n),
            "wrong_at_0.8_count": sum(c >= 0.8 for c in wrong), "n": n}


def with_intervals(pairs, rounds: int = 500, seed: int = 0) -> dict:
    """:func:`reliability`, and a 95% bootstrap interval (over requests) of each figure."""
    point = reliability(pairs)
    rng = random.Random(seed)
    draws = [reliability([pairs[rng.randrange(len(pairs))] for _ in pairs])
             for _ in range(rounds)]
    for key in ("ece", "auroc", "wrong_at_0.8", "accuracy", "mean_confidence"):
        xs = sorted(d[key] for d in draws if d[key] == d[key])
        if xs:
            point[key + "_95"] = [xs[int(0.025 * (len(xs) - 1))], xs[int(0.975 * (len(xs) - 1))]]
    return point


def accuracy(rows, chooser) -> float:
    return 100 * sum(r["gold"][chooser(r)] for r in rows) / max(1, len(rows))


def folds_of(rows, k: int, seed: int = 0) -> list[int]:
    """Dataset rows in k random folds; floors rows by building, buildings spread over folds."""
    rng = random.Random(seed)
    buildings = sorted({r["group"] for r in rows if r["set"] == "floors"})
    rng.shuffle(buildings)
    of_building = {b: i % k for i, b in enumerate(buildings)}
    out = []
    for r in rows:
        out.append(of_building[r["group"]] if r["set"] == "floors" else rng.randrange(k))
    return out


def held_out(rows, k, l2, fw, blind=None, bw: float = 0.0):
    """Each row's fold, and the answer the reranker fitted on the other folds gives it (and on
    the held-out sets' answers of buildings outside the fold, weighed ``bw``)."""
    fold = folds_of(rows, k)
    chosen = [None] * len(rows)
    probs = [None] * len(rows)
    for f in range(k):
        train = [r for r, g in zip(rows, fold) if g != f]
        buildings = {r["group"] for r, g in zip(rows, fold) if g == f and r["set"] == "floors"}
        if bw > 0:
            train += [r for rs in blind.values() for r in rs if r["group"] not in buildings]
        w = fit(train, l2, fw, bw)
        dc = destination_confidence(train)
        for i, (r, g) in enumerate(zip(rows, fold)):
            if g == f:
                chosen[i], probs[i] = answer(r, w, dc)
    return fold, chosen, probs


def fit_confidence(rows, l2: float = 0.01) -> dict:
    """The confidence model of drawn maps (navplan.decode.rerank.calibrated): a logistic
    regression of "the answer is right" over confidence_features, on answers given on floors
    (``rows`` with their ``chosen`` plan and ``probs``; requests that only name a place keep
    their own fitted confidence)."""
    use = [r for r in rows if own_confidence(r)]
    x = torch.tensor([confidence_features(r["features"], r["probs"], r["chosen"]) for r in use],
                     dtype=torch.float64)
    y = torch.tensor([float(r["gold"][r["chosen"]]) for r in use], dtype=torch.float64)
    mean, std = x.mean(0), x.std(0).clamp_min(1e-6)
    z = (x - mean) / std
    w = torch.zeros(x.shape[1], dtype=torch.float64, requires_grad=True)
    b = torch.zeros((), dtype=torch.float64, requires_grad=True)
    opt = torch.optim.LBFGS([w, b], max_iter=200, line_search_fn="strong_wolfe")

    def closure():
        opt.zero_grad()
        loss = torch.nn.functional.binary_cross_entropy_with_logits(z @ w + b, y) \
            + l2 * (w ** 2).sum()
        loss.backward()
        return loss

    opt.step(closure)
    weights = (w.detach() / std)
    return {"features": list(CONFIDENCE_FEATURES), "weights": weights.tolist(),
            "bias": float(b.detach() - (weights * mean).sum())}


def own_confidence(r) -> bool:
    """Whether the confidence model gives this answer's confidence: a request on a map drawn
    by hand (the floors, dev or held-out) that does more than name a place."""
    return r["set"] in ("floors", "blind") and not (r["destination"] and any(r["route_top"]))


def confident(r, model) -> tuple[float, bool]:
    """(the answer's confidence with the confidence model ``model``, whether it is right)."""
    p = calibrated(r["probs"], r["chosen"], r["features"], model) \
        if model is not None and own_confidence(r) else r["probs"]
    return p[r["chosen"]], bool(r["gold"][r["chosen"]])


def load_blind(pattern: str = BLIND_ANSWERS) -> dict[str, list[dict]]:
    """The held-out floors sets' replayed answers (scripts/replay_blind.py), by set."""
    root = Path(__file__).resolve().parents[1]
    return {str(Path(f).parent.relative_to(root)): json.loads(Path(f).read_text())["rows"]
            for f in sorted(root.glob(pattern))}


class NewBuildings:
    """The held-out sets' answers as a new building gets them from this reranker: a set's
    requests (their candidates as measured) answered by weights fitted on the dev sets less
    that set's buildings (the same instructions joined the floors dev set) and on the other
    sets' answers (``without`` leaves more sets out, for the confidence model's nesting)."""

    def __init__(self, rows, blind, l2, fw, bw):
        self.rows, self.blind, self.setting = rows, blind, (l2, fw, bw)
        self._answers = {}

    def answered(self, target: str, without: frozenset = frozenset()) -> list[dict]:
        key = (target, without)
        if key not in self._answers:
            out = without | {target}
            buildings = {r["group"] for s in out for r in self.blind[s]}
            train = [r for r in self.rows
                     if not (r["set"] == "floors" and r["group"] in buildings)]
            if self.setting[2] > 0:
                train += [r for s, rs in self.blind.items() if s not in out for r in rs]
            w = fit(train, *self.setting)
            dc = destination_confidence(train)
            self._answers[key] = [dict(r, **dict(zip(("chosen", "probs"), answer(r, w, dc))))
                                  for r in self.blind[target]]
        return self._answers[key]

    def accuracy(self) -> float:
        answers = [r for s in self.blind for r in self.answered(s)]
        return 100 * sum(r["gold"][r["chosen"]] for r in answers) / max(1, len(answers))

    def for_confidence(self, without: frozenset = frozenset()) -> list[dict]:
        """Every set's answers but ``without``'s, each answered without itself and those."""
        return [r for s in self.blind if s not in without for r in self.answered(s, without)]


def blind_confidence(new: NewBuildings) -> dict:
    """The confidence model's penalty chosen on the held-out sets one by one (fitted on the
    others' answers, scored on the one left out, every answer the reranker's on a building it
    was not fitted on), its figures there beside the reranker's own, and whether it is kept
    (a lower log loss on the left-out sets than the reranker's)."""
    def left_out(l2):
        pairs, per = [], {}
        for held in new.blind:
            model = fit_confidence(new.for_confidence(frozenset({held})), l2)
            got = [confident(r, model) for r in new.answered(held) if own_confidence(r)]
            pairs += got
            per[held] = reliability(got)["ece"]
        return pairs, per
    raw = [confident(r, None) for r in new.for_confidence() if own_confidence(r)]
    tried = {l2: left_out(l2) for l2 in CONFIDENCE_L2S}
    losses = {l2: log_loss(p) for l2, (p, _) in tried.items()}
    l2 = min(CONFIDENCE_L2S, key=lambda v: (round(losses[v], 9), -v))
    return {"l2": l2, "kept": losses[l2] < log_loss(raw),
            "log_loss": {"reranker": log_loss(raw), "confidence_model": losses[l2],
                         "by_l2": {str(v): losses[v] for v in CONFIDENCE_L2S}},
            "left_out": with_intervals(tried[l2][0]), "left_out_ece_by_set": tried[l2][1],
            "reranker_alone": with_intervals(raw),
            "sets": {s: len(rs) for s, rs in new.blind.items()}}


def calibrated_held_out(rows, fold, chosen, probs, answers, l2) -> list:
    """Each dev row's probabilities after the confidence model, fitted on the held-out sets'
    ``answers`` less those of the row's fold's buildings (a set that joined the dev set holds
    the same instructions)."""
    out = list(probs)
    for f in sorted(set(fold)):
        buildings = {r["group"] for r, g in zip(rows, fold) if g == f and r["set"] == "floors"}
        model = fit_confidence([r for r in answers if r["group"] not in buildings], l2)
        for i, g in enumerate(fold):
            if g == f and own_confidence(rows[i]):
                out[i] = calibrated(probs[i], chosen[i], rows[i]["features"], model)
    return out


def log_loss(pairs) -> float:
    """The mean log loss of (confidence, right) pairs."""
    return -sum(math.log(min(max(p, 1e-6), 1 - 1e-6)) if ok
                else math.log(1 - min(max(p, 1e-6), 1 - 1e-6)) for p, ok in pairs) \
        / max(1, len(pairs))


def log_loss_of(rows, chosen, probs) -> dict:
    return {s: log_loss([(p[c], bool(r["gold"][c])) for r, c, p in zip(rows, chosen, probs)
                         if r["set"] == s]) for s in ("dataset", "floors")}


def cross_validate(rows, k, l2, fw, calibration: bool = False, confidence: dict | None = None,
                   blind=None, bw: float = 0.0):
    """Each setting's accuracy on held-out folds; with ``calibration``, the held-out answers'
    confidence figures (with intervals), and the clarify margin chosen on them with its F1;
    with ``confidence`` too (the held-out sets' answers and the confidence model's penalty),
    those figures after the confidence model, and the raw reranker's beside them."""
    fold, chosen, probs = held_out(rows, k, l2, fw, blind, bw)
    out = {s: accuracy([r for r in rows if r["set"] == s],
                       lambda r, c=dict(zip(map(id, rows), chosen)): c[id(r)])
           for s in ("dataset", "floors")}
    if confidence:
        raw = probs
        probs = calibrated_held_out(rows, fold, chosen, raw, confidence["answers"],
                                    confidence["l2"])
        out["log_loss"] = {"reranker": log_loss_of(rows, chosen, raw),
                           "confidence_model": log_loss_of(rows, chosen, probs)}
        out["calibration_reranker_alone"] = {
            s: with_intervals([(p[c], bool(r["gold"][c])) for r, c, p in
                               zip(rows, chosen, raw) if r["set"] == s])
            for s in ("dataset", "floors")}
    if calibration:
        out["calibration"] = {s: with_intervals([(p[c], bool(r["gold"][c])) for r, c, p in
                                                 zip(rows, chosen, probs) if r["set"] == s])
                              for s in ("dataset", "floors")}
        # asking: where the chosen plan's probability is within the margin of the next one;
        # it helps where the chosen plan is wrong and that next one right
        cases = {s: [] for s in ("dataset", "floors")}
        for r, c, p in zip(rows, chosen, probs):
            others = [i for i in range(len(p)) if i != c]
            if others:
                j = max(others, key=lambda i: p[i])
                cases[r["set"]].append((p[c] - p[j], (not r["gold"][c]) and r["gold"][j]))
        margin = choose_margin(cases["dataset"] + cases["floors"])["margin"]
        out["clarify"] = {"margin": margin, **{s: clarify_scores(cases[s], margin)
                                               for s in cases}}
    return out


def setting(key: str) -> dict:
    """A grid key's settings: "l2=0.01 floors_weight=3.0 blind_weight=0.0" -> a dict."""
    return {k: float(v) for k, v in (part.split("=") for part in key.split())}


def features_key(model_path, floors) -> dict:
    """What the collected features depend on: the model's bytes, every floors file's, and the
    committed source tree (None where src/ has uncommitted changes)."""
    digest = hashlib.sha256()
    for f in sorted(Path(floors).glob("*.yaml")):
        digest.update(f.name.encode() + b"\0" + f.read_bytes())
    src = Path(__file__).resolve().parents[1] / "src"
    dirty = worktree_dirty(src)
    tree = subprocess.run(["git", "rev-parse", "HEAD:src"], cwd=src, capture_output=True,
                          text=True).stdout.strip()
    return {"model": hashlib.sha256(Path(model_path).read_bytes()).hexdigest(),
            "floors": digest.hexdigest(), "code": None if dirty or not tree else tree}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--model", default=None, help="checkpoint (default: the bundled model)")
    ap.add_argument("--data", default=None, help="the dataset's directory (NAVPLAN_DATA)")
    ap.add_argument("--floors", default=str(DEFAULT_FLOORS))
    ap.add_argument("--folds", type=int, default=5)
    ap.add_argument("--features", default="runs/rerank/features.json",
                    help="where the collected features are kept (reused only when the model, "
                         "the floors files and the committed code are the same)")
    ap.add_argument("--blind", default=BLIND_ANSWERS,
                    help="the held-out floors sets' replayed answers the confidence of drawn "
                         "maps is fitted on (a glob under the repository; scripts/replay_blind.py)")
    ap.add_argument("--out", default=str(RERANK_WEIGHTS))
    args = ap.parse_args(argv)
    nav = Navigator.load(args.model, threads=1)
    feats = Path(args.features)
    key = features_key(nav.path, args.floors)
    kept = json.loads(feats.read_text()) if feats.is_file() else None
    # a dev set that grew, a model or a reader that changed gives other features: reuse the
    # collected ones only for the very same inputs (never with uncommitted code)
    rows = kept["rows"] if isinstance(kept, dict) and key["code"] and kept.get("key") == key \
        else None
    if rows is None:
        cfg = nav.model.config
        ds = dataset_for(cfg, args.data)
        dev = ds.examples["dev"]
        items = [{"id": f"dev-{ex.index}", "tokens": bi.tokens, "map": bi.map,
                  "start": bi.start, "gold": list(ex.behaviors), "group": ex.map_id,
                  "set": "dataset"} for ex, bi in zip(dev, example_items(dev, ds.maps))]
        for fl in load_floors(args.floors):
            for it in fl.items:
                items.append({"id": it.id, "tokens": instruction_tokens(it.instruction),
                              "map": fl.map, "start": it.start, "gold": it.behaviors,
                              "group": fl.name, "set": "floors"})
        rows = collect(nav, items, "candidates")
        feats.parent.mkdir(parents=True, exist_ok=True)
        feats.write_text(json.dumps({"key": key, "rows": rows}))
    report = {}
    for s in ("dataset", "floors"):
        sub = [r for r in rows if r["set"] == s]
        report[s] = {"n": len(sub),
                     "greedy": accuracy(sub, lambda r: r["greedy"].index(True)),
                     "routes_alone": accuracy(sub, lambda r: r["route_top"].index(True)
                                              if any(r["route_top"]) else 0),
                     "oracle": 100 * sum(any(r["gold"]) for r in sub) / max(1, len(sub))}
    print(json.dumps(report, indent=1))
    blind = load_blind(args.blind)
    grid = {}
    for l2 in L2S:
        for fw in FLOOR_WEIGHTS:
            for bw in BLIND_WEIGHTS if blind else (0.0,):
                cv = cross_validate(rows, args.folds, l2, fw, blind=blind, bw=bw)
                cv["new_buildings"] = NewBuildings(rows, blind, l2, fw, bw).accuracy() \
                    if blind else None
                grid[f"l2={l2} floors_weight={fw} blind_weight={bw}"] = cv
                print(f"l2 {l2:<6} floors weight {fw:<5} blind weight {bw:<5} CV dataset dev "
                      f"{cv['dataset']:.2f}  floors {cv['floors']:.2f}  new buildings "
                      f"{cv['new_buildings'] or 0:.2f}", flush=True)
    # the setting whose mean of the dataset's dev and the floors' is highest, the floors read
    # as a new building gets them (the held-out sets' answers as measured, set by set) where
    # there are such answers; among ties the stronger penalty (the simpler model)
    def merit(k):
        floors = grid[k]["new_buildings"] if blind else grid[k]["floors"]
        return (round((grid[k]["dataset"] + floors) / 2, 9), setting(k)["l2"])
    best = max(grid, key=merit)
    l2, fw, bw = (setting(best)[v] for v in ("l2", "floors_weight", "blind_weight"))
    new = NewBuildings(rows, blind, l2, fw, bw)
    conf = blind_confidence(new) if blind else {"kept": False, "sets": {}}
    print(f"confidence model on the held-out sets' answers {json.dumps(conf)}: "
          f"{'kept' if conf['kept'] else 'left out'}", flush=True)
    accuracy_new = grid[best]["new_buildings"]
    grid[best] = cross_validate(rows, args.folds, l2, fw, calibration=True,
                                confidence={"answers": new.for_confidence(), "l2": conf["l2"]}
                                if conf["kept"] else None, blind=blind, bw=bw)
    grid[best]["new_buildings"] = accuracy_new
    grid[best]["confidence_model"] = conf
    print(f"calibration of the chosen plan's probability (cross-validated): "
          f"{json.dumps(grid[best]['calibration'])}")
    w = fit(rows + [r for rs in blind.values() for r in rs], l2, fw, bw)
    confidence = fit_confidence(new.for_confidence(), conf["l2"]) if conf["kept"] else None
    doc = {"weights": dict(zip(FEATURES, w)),
           "destination_confidence": destination_confidence(rows),
           "clarify_margin": grid[best]["clarify"]["margin"],
           **({"confidence": confidence} if confidence else {}),
           "fitted": {"command": command_line("python scripts/fit_rerank.py", argv),
                      "commit": git_commit(), "date": utc_now(), "model": repo_path(nav.path),
                      "l2": l2, "floors_weight": fw, "blind_weight": bw,
                      "folds": args.folds,
                      "graphs": "dataset dev: layout rebuilt, leak-free; floors: data/floors "
                                "layout maps",
                      "dev": report, "cross_validated": grid[best], "grid": grid}}
    Path(args.out).write_text(json.dumps(doc, indent=1) + "\n")
    print(f"wrote {args.out}: {best}, CV {grid[best]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
