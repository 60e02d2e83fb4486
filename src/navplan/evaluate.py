"""Predictions and metrics for a list of examples or a whole split."""
from __future__ import annotations

from pathlib import Path

from .cache import IdentityCache
from .config import DEFAULT_DECODER
from .data.batch import make_batch
from .data.dataset import example_graph
from .decode import DecodeSpec, Ensemble, Plan, decode
from .devices import device_of
from .files import write_atomic
from .metrics import goal_reached, score


def predict(model, examples, maps, spec: DecodeSpec | str = DEFAULT_DECODER, batch_size: int = 256,
            cache: IdentityCache | None = None, mask_map=None,
            progress: str | None = None) -> list[Plan]:
    """Plans for ``examples`` from a model or an Ensemble (see :func:`navplan.decode.decode`),
    decoded in batches sorted by length (less padding). ``mask_map(graph) -> graph``: the map
    the decoders walk in place of the one the model encodes (scripts/dense_maps.py: a mask
    that may enter doors the encoder never saw). ``progress``: a name for a progress bar on
    standard error (navplan.progress: silent off a terminal), for commands that run minutes."""
    from .progress import steps_bar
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
        items = [(examples[i].tokens, example_graph(examples[i], maps), examples[i].start, None)
                 for i in idx]
        batch = make_batch(items, ensemble.vocabs, cache, device=device)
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

