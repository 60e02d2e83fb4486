"""Predictions and metrics for a list of examples or a whole split, and the cache of the
evaluations a commit has already made of a checkpoint (`navplan reproduce`'s)."""
from __future__ import annotations

import hashlib
import json
from pathlib import Path

from .metrics import goal_reached, score
from ..core.cache import IdentityCache
from ..core.config import DEFAULT_DECODER
from ..core.devices import device_of
from ..core.files import write_atomic
from ..core.progress import steps_bar
from ..data.batch import example_items, make_batch
from ..data.dataset import example_graph
from ..decode import DecodeSpec, Ensemble, Plan, decode


def predict(model, examples, maps, spec: DecodeSpec | str = DEFAULT_DECODER, batch_size: int = 256,
            cache: IdentityCache | None = None, mask_map=None,
            progress: str | None = None) -> list[Plan]:
    """Plans for ``examples`` from a model or an Ensemble (see :func:`navplan.decode.decode`),
    decoded in batches sorted by length (less padding). ``mask_map(graph) -> graph``: the map
    the decoders walk in place of the one the model encodes (scripts/dense_maps.py: a mask
    that may enter doors the encoder never saw). ``progress``: a name for a progress bar on
    standard error (navplan.core.progress: silent off a terminal), for commands that run minutes."""
    spec = DecodeSpec.of(spec)
    order = sorted(range(len(examples)), key=lambda i: len(examples[i].tokens))
    plans: list[Plan | None] = [None] * len(examples)
    cache = IdentityCache() if cache is None else cache
    graph_cache = IdentityCache()  # each map's graph encoding, made once across batches
    ensemble = Ensemble.of(model)
    device = device_of(ensemble)
    bar = steps_bar(len(examples), progress, unit="example") if progress else None
    for b in range(0, len(order), batch_size):
        idx = order[b:b + batch_size]
        batch = make_batch(example_items([examples[i] for i in idx], maps), ensemble.vocabs,
                           cache, device=device)
        if mask_map is not None:
            batch.maps = [mask_map(m) for m in batch.maps]
        memory = ensemble.encode(batch, graph_cache)
        for i, p in zip(idx, decode(ensemble, batch, spec, memory=memory)):
            plans[i] = p
        if bar is not None:
            bar.update(len(idx))
    if bar is not None:
        bar.close()
    return plans  # type: ignore[return-value]


def evaluate_examples(model, examples, maps, spec: DecodeSpec | str = DEFAULT_DECODER, **opts):
    """(metrics, plans) of ``examples``; ``opts`` go to :func:`predict`."""
    plans = predict(model, examples, maps, spec, **opts)
    metrics = score([p.behaviors for p in plans], [ex.behaviors for ex in examples],
                    goal_reached=goal_reached(plans, examples, maps))
    return metrics, plans


def write_predictions(path: str | Path, plans) -> None:
    """One plan a line (behaviors only), aligned with the split's .answer file."""
    write_atomic(path, "".join(" ".join(p.behaviors) + "\n" for p in plans))


class EvaluationCache:
    """Evaluations this code has already made of these checkpoints, so that a reproduction run
    again (after an interruption, or split over processes with --models) does not decode again.

    One JSON file per evaluation under ``root``, named by a hash of everything the figures depend
    on: the commit, the checkpoints' SHA-256, the decoder and its options, and the examples with
    their maps. Only a clean commit is trusted (uncommitted code could decode differently), so
    with a dirty or unknown tree nothing is read or written.
    """

    def __init__(self, root: Path, commit: str):
        self.root = Path(root)
        self.commit = commit
        self.enabled = commit != "unknown" and not commit.endswith("-dirty")
        self._file_sha: dict[str, str] = {}
        self._examples_sha = IdentityCache()   # example list -> digest

    def _sha(self, path) -> str:
        path = str(path)
        if path not in self._file_sha:
            self._file_sha[path] = hashlib.sha256(Path(path).read_bytes()).hexdigest()
        return self._file_sha[path]

    def _examples(self, examples, maps) -> str:
        return self._examples_sha.get_or_make(examples, lambda exs: _examples_digest(exs, maps))

    def evaluate(self, model, checkpoints, examples, maps, spec: DecodeSpec):
        """evaluate_examples(model, examples, maps, spec), from the cache if there."""
        if not self.enabled:
            return evaluate_examples(model, examples, maps, spec, progress=spec.name)
        key = json.dumps([self.commit, [self._sha(c) for c in checkpoints], spec.name,
                          sorted(spec.settings().items()), self._examples(examples, maps)])
        path = self.root / (hashlib.sha256(key.encode()).hexdigest()[:32] + ".json")
        if path.is_file():
            saved = json.loads(path.read_text())
            return saved["metrics"], [Plan(behaviors=b) for b in saved["behaviors"]]
        metrics, plans = evaluate_examples(model, examples, maps, spec, progress=spec.name)
        # atomic: a killed run leaves no half-written entry (processes may share the cache)
        write_atomic(path, json.dumps({"key": json.loads(key), "metrics": metrics,
                                       "behaviors": [list(p.behaviors) for p in plans]}))
        return metrics, plans


def _examples_digest(examples, maps) -> str:
    h = hashlib.sha256()
    for ex in examples:
        h.update(repr((ex.map_id, ex.start, ex.goal, ex.tokens, ex.behaviors)).encode())
    graphs: dict = {}
    for ex in examples:
        graphs.setdefault(id(example_graph(ex, maps)), example_graph(ex, maps))
    for g in graphs.values():
        h.update(g.to_line().encode())
    return h.hexdigest()
