"""What an answer's ``confidence`` means, and the fitting that makes it mean it.

Every translation scores a small set of *candidates*: the plan the decoder chose and the
:data:`CANDIDATES` best distinct executable plans of a beam search (navplan.decode.nbest), each
by its total log-probability under the model (teacher-forced, unmasked, <eos> included). A
candidate's raw share is ``softmax(log_prob / T)`` over that set; a :class:`Calibration`
maps the share to the chance that the candidate is *exactly* the right plan:

- ``temperature``: the share at the temperature ``T`` fitted on dev (log loss of "the chosen
  plan is right");
- ``isotonic``: that share, then a monotone map fitted on dev by pool-adjacent-violators
  (piecewise linear between the pooled blocks), for what one temperature cannot bend.

The calibration, the clarify ``margin`` and how they were chosen live in the checkpoint
(``ckpt["calibration"]``), written by ``navplan calibrate`` (:func:`fit`), so every interface
that loads the checkpoint answers with them. A checkpoint without one answers with the raw
shares (``method: none``) and says so (``Navigator.info``).

Numbers only: the decoding is navplan.api's (``navplan calibrate`` translates dev through the
same ``Navigator.run`` every interface calls and hands the candidates here), the reports are
apps/cli/cmd_calibrate.py's.
"""
from __future__ import annotations

import math
import random
from dataclasses import asdict, dataclass, field

from ..core.errors import NavplanError
from ..core.files import write_atomic

CANDIDATES = 5          # beam candidates scored beside the chosen plan (and the most k lists)
METHODS = ("none", "temperature", "isotonic")
DEFAULT_MARGIN = 0.1    # clarify below this gap where a checkpoint records none of its own
BINS = 10               # of the reliability table and the expected calibration error
MIN_SAMPLES = 20        # dev examples below which 5 folds cannot fit and measure


def shares(log_probs: list[float], temperature: float = 1.0) -> list[float]:
    """softmax(log_probs / T): each candidate's share of the candidates' probability."""
    top = max(log_probs)
    w = [math.exp((lp - top) / temperature) for lp in log_probs]
    total = sum(w)
    return [x / total for x in w]


@dataclass
class Calibration:
    method: str = "none"
    temperature: float = 1.0
    knots_x: list[float] = field(default_factory=list)    # isotonic: share -> probability
    knots_y: list[float] = field(default_factory=list)
    margin: float = DEFAULT_MARGIN     # clarify when the best two are closer than this
    fitted: dict = field(default_factory=dict)   # how: decoder, split, examples, figures

    def __post_init__(self):
        if self.method not in METHODS:
            raise NavplanError(f"unknown calibration method {self.method!r} (expected one of "
                               f"{', '.join(METHODS)})")
        ok = (isinstance(self.temperature, (int, float)) and math.isfinite(self.temperature)
              and self.temperature > 0 and isinstance(self.margin, (int, float))
              and 0 <= self.margin <= 1 and len(self.knots_x) == len(self.knots_y)
              and (self.method != "isotonic" or len(self.knots_x) >= 1))
        if not ok:
            raise NavplanError("a corrupt calibration record in the checkpoint (temperature > "
                               "0, margin in [0, 1], isotonic knots in pairs)")

    @classmethod
    def of_checkpoint(cls, ckpt: dict) -> "Calibration":
        rec = ckpt.get("calibration")
        if not rec:
            return cls()
        if not isinstance(rec, dict):
            raise NavplanError("a corrupt calibration record in the checkpoint")
        known = {k: rec[k] for k in ("method", "temperature", "knots_x", "knots_y", "margin",
                                     "fitted") if k in rec}
        return cls(**known)

    def to_dict(self) -> dict:
        return asdict(self)

    def summary(self) -> dict:
        """What GET /healthz and Navigator.info say of it."""
        return {"method": self.method, "temperature": round(self.temperature, 4),
                "margin": self.margin, **{k: self.fitted[k] for k in
                                          ("decoder", "split", "examples", "ece") if k in
                                          self.fitted}}

    def map_share(self, s: float) -> float:
        if self.method != "isotonic":
            return s
        return _interp(s, self.knots_x, self.knots_y)

    def probabilities(self, log_probs: list[float]) -> list[float]:
        """The chance each candidate (the chosen plan first) is exactly the right plan."""
        return [self.map_share(s) for s in shares(log_probs, self.temperature)]


def _interp(x: float, xs: list[float], ys: list[float]) -> float:
    if x <= xs[0]:
        return ys[0]
    if x >= xs[-1]:
        return ys[-1]
    lo, hi = 0, len(xs) - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if xs[mid] <= x:
            lo = mid
        else:
            hi = mid
    t = (x - xs[lo]) / (xs[hi] - xs[lo]) if xs[hi] > xs[lo] else 0.0
    return ys[lo] + t * (ys[hi] - ys[lo])


# --------------------------------------------------------------------------- the figures

def reliability(conf: list[float], correct: list[bool], bins: int = BINS) -> list[dict]:
    """Equal-width bins of confidence: per bin its range, count, mean confidence, accuracy."""
    rows = []
    for b in range(bins):
        lo, hi = b / bins, (b + 1) / bins
        idx = [i for i, c in enumerate(conf) if lo <= c < hi or (b == bins - 1 and c == 1.0)]
        rows.append({"lo": lo, "hi": hi, "n": len(idx),
                     "confidence": sum(conf[i] for i in idx) / len(idx) if idx else None,
                     "accuracy": sum(correct[i] for i in idx) / len(idx) if idx else None})
    return rows


def ece(conf: list[float], correct: list[bool], bins: int = BINS) -> float:
    """Expected calibration error: the count-weighted mean |accuracy - confidence| of the bins."""
    n = len(conf)
    return sum(r["n"] / n * abs(r["accuracy"] - r["confidence"])
               for r in reliability(conf, correct, bins) if r["n"])


def ece_interval(conf: list[float], correct: list[bool], resamples: int = 200,
                 seed: int = 0) -> tuple[float, float]:
    """A 95% bootstrap interval of :func:`ece` (examples resampled with replacement): how much
    of a split's ECE is the sampling noise of ~1,000 examples in 10 bins."""
    rng = random.Random(seed)
    n = len(conf)
    values = []
    for _ in range(resamples):
        idx = [rng.randrange(n) for _ in range(n)]
        values.append(ece([conf[i] for i in idx], [correct[i] for i in idx]))
    values.sort()
    return values[int(0.025 * resamples)], values[int(0.975 * resamples) - 1]


def log_loss(p: list[float], y: list[bool]) -> float:
    eps = 1e-6
    return -sum(math.log(min(max(q, eps), 1 - eps)) if t else math.log(1 - min(max(q, eps),
                                                                               1 - eps))
                for q, t in zip(p, y)) / len(p)


# --------------------------------------------------------------------------- the fitting

@dataclass
class Sample:
    """One translated example: its candidates' log-probabilities (the chosen plan first) and
    which of them is the gold plan."""
    log_probs: list[float]
    correct: list[bool]
    step_confidence: float | None = None   # the per-step geometric mean, for comparison


def top_shares(samples: list[Sample], temperature: float) -> list[float]:
    return [shares(s.log_probs, temperature)[0] for s in samples]


def fit_temperature(samples: list[Sample]) -> float:
    """The T that minimises the log loss of "the chosen plan is right" (golden section on
    log T over [0.05, 20], after a coarse grid)."""
    y = [s.correct[0] for s in samples]

    def loss(logt):
        return log_loss(top_shares(samples, math.exp(logt)), y)
    grid = [math.log(0.05) + i * (math.log(20) - math.log(0.05)) / 40 for i in range(41)]
    best = min(grid, key=loss)
    step = grid[1] - grid[0]
    a, b = best - step, best + step
    g = (math.sqrt(5) - 1) / 2
    for _ in range(40):
        c, d = b - g * (b - a), a + g * (b - a)
        if loss(c) < loss(d):
            b = d
        else:
            a = c
    return math.exp((a + b) / 2)


def fit_isotonic(x: list[float], y: list[bool]) -> tuple[list[float], list[float]]:
    """Pool adjacent violators: the non-decreasing fit of y on x, as the (mean x, mean y) of
    each pooled block (what :func:`_interp` reads)."""
    order = sorted(range(len(x)), key=lambda i: x[i])
    blocks: list[list[float]] = []          # [sum x, sum y, count]
    for i in order:
        blocks.append([x[i], float(y[i]), 1])
        while len(blocks) > 1 and blocks[-2][1] / blocks[-2][2] >= blocks[-1][1] / blocks[-1][2]:
            sx, sy, n = blocks.pop()
            blocks[-1][0] += sx
            blocks[-1][1] += sy
            blocks[-1][2] += n
    return [b[0] / b[2] for b in blocks], [b[1] / b[2] for b in blocks]


def fit_method(samples: list[Sample], method: str) -> Calibration:
    if method == "none":
        return Calibration()
    t = fit_temperature(samples)
    if method == "temperature":
        return Calibration("temperature", t)
    xs, ys = fit_isotonic(top_shares(samples, t), [s.correct[0] for s in samples])
    return Calibration("isotonic", t, xs, ys)


def cross_validated_ece(samples: list[Sample], method: str, folds: int = 5) -> float:
    """ECE of ``method`` fitted on 4/5 of ``samples`` and measured on the rest, pooled over
    the folds (every sample scored once, by a calibration that never saw it)."""
    conf, y = [], []
    for f in range(folds):
        train = [s for i, s in enumerate(samples) if i % folds != f]
        held = [s for i, s in enumerate(samples) if i % folds == f]
        cal = fit_method(train, method)
        conf += [cal.probabilities(s.log_probs)[0] for s in held]
        y += [s.correct[0] for s in held]
    return ece(conf, y)


def clarify_cases(samples: list[Sample], cal: Calibration) -> list[tuple[float, bool]]:
    """Per sample with a second candidate: (the gap between the chosen plan's probability and
    the best other's, whether asking would have helped: the chosen plan is wrong and that
    other one is right)."""
    out = []
    for s in samples:
        if len(s.log_probs) < 2:
            continue
        p = cal.probabilities(s.log_probs)
        j = max(range(1, len(p)), key=lambda i: p[i])
        out.append((p[0] - p[j], (not s.correct[0]) and s.correct[j]))
    return out


def clarify_scores(cases: list[tuple[float, bool]], margin: float) -> dict:
    """Asking where the gap is below ``margin``: how often, and the precision, recall and F1
    of asking against "asking would have helped"."""
    asked = [h for g, h in cases if g < margin]
    helped = sum(h for _, h in cases)
    tp = sum(asked)
    precision = tp / len(asked) if asked else 0.0
    recall = tp / helped if helped else 0.0
    f1 = 2 * precision * recall / (precision + recall) if tp else 0.0
    return {"margin": margin, "asked": len(asked), "of": len(cases), "helped": helped,
            "precision": precision, "recall": recall, "f1": f1}


def choose_margin(cases: list[tuple[float, bool]]) -> dict:
    """The margin in 0.01 steps with the best F1 of asking (the smallest among ties)."""
    return max((clarify_scores(cases, m / 100) for m in range(1, 101)),
               key=lambda r: (round(r["f1"], 9), -r["margin"]))


def fit(samples: list[Sample], decoder: str, split: str = "dev") -> tuple[Calibration, dict]:
    """The calibration for ``samples`` (a dev split translated with ``decoder``): the method
    with the lowest 5-fold cross-validated ECE on them, refitted on all of them, and the clarify
    margin with the best F1 on them. Returns it and the figures of the choice."""
    if len(samples) < MIN_SAMPLES:
        raise NavplanError(f"calibration needs at least {MIN_SAMPLES} {split} examples to fit "
                           f"and cross-validate on (got {len(samples)})")
    cv = {m: cross_validated_ece(samples, m) for m in METHODS}
    method = min(("temperature", "isotonic"), key=lambda m: cv[m])
    cal = fit_method(samples, method)
    cases = clarify_cases(samples, cal)
    chosen = choose_margin(cases)
    cal.margin = chosen["margin"]
    conf = [cal.probabilities(s.log_probs)[0] for s in samples]
    cal.fitted = {"decoder": decoder, "split": split, "examples": len(samples),
                  "candidates": CANDIDATES, "ece": round(ece(conf, [s.correct[0]
                                                                    for s in samples]), 4),
                  "cross_validated_ece": {m: round(v, 4) for m, v in cv.items()},
                  "clarify": {k: (round(v, 4) if isinstance(v, float) else v)
                              for k, v in chosen.items()}}
    return cal, cv


# --------------------------------------------------------------------------- a split

def _step_confidence(s: Sample) -> float:
    if s.step_confidence is None:
        raise ValueError("a sample without its per-step confidence cannot be scored uncalibrated")
    return s.step_confidence


def figures(cal: Calibration | None, samples: list[Sample]) -> dict:
    """Of one split under ``cal``: ECE, accuracy, mean confidence, the reliability table and
    the clarify rule's figures at ``cal.margin``. ``cal`` None: the per-step geometric mean
    (what answers called confidence before calibration), no clarify."""
    conf = [cal.probabilities(s.log_probs)[0] if cal is not None else _step_confidence(s)
            for s in samples]
    y = [s.correct[0] for s in samples]
    if cal is None:
        return {"n": len(samples), "ece": ece(conf, y), "accuracy": sum(y) / len(y),
                "mean_confidence": sum(conf) / len(conf), "log_loss": log_loss(conf, y),
                "reliability": reliability(conf, y)}
    cases = clarify_cases(samples, cal)
    return {"n": len(samples), "ece": ece(conf, y), "ece_95": ece_interval(conf, y),
            "accuracy": sum(y) / len(y),
            "mean_confidence": sum(conf) / len(conf), "log_loss": log_loss(conf, y),
            "in_top": sum(any(s.correct) for s in samples) / len(samples),
            "reliability": reliability(conf, y),
            "clarify": clarify_scores(cases, cal.margin),
            "clarify_curve": [clarify_scores(cases, m / 100) for m in range(5, 55, 5)]}


def picture(rows_by_split: dict[str, dict[str, dict]], path) -> None:
    """Reliability diagrams, one panel a split: accuracy against confidence per bin, raw
    shares and calibrated, the diagonal perfect calibration, bar widths the bins' counts."""
    # the pictures' library, loaded only to draw one
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt   # after use("Agg"): no window system here
    splits = list(rows_by_split)
    fig, axes = plt.subplots(1, len(splits), figsize=(4.2 * len(splits), 4.2), squeeze=False)
    for ax, split in zip(axes[0], splits):
        ax.plot([0, 1], [0, 1], color="#999999", lw=1, ls="--", label="perfect")
        for label, color in (("raw share", "#d62728"), ("calibrated", "#1f77b4")):
            rows = [r for r in rows_by_split[split][label]["reliability"] if r["n"]]
            ax.plot([r["confidence"] for r in rows], [r["accuracy"] for r in rows], "o-",
                    color=color, label=f"{label} (ECE {rows_by_split[split][label]['ece']:.3f})")
        ax.set_xlim(0, 1)
        ax.set_ylim(0, 1)
        ax.set_xlabel("confidence (mean of the bin)")
        ax.set_title(split)
        ax.grid(alpha=0.3)
        ax.legend(loc="upper left", fontsize=8)
    axes[0][0].set_ylabel("exact match (accuracy of the bin)")
    fig.tight_layout()
    try:    # atomic, as every file navplan writes (navplan.core.files)
        write_atomic(path, lambda f: fig.savefig(f, format="png", dpi=110))
    finally:
        plt.close(fig)
