"""Checkpoints hold everything needed to use or resume a model: weights, config, vocabularies,
the data manifest (original or rebuilt graphs) and, for resuming, optimizer and RNG state.
Writes are atomic (navplan.core.files: temp file, fsync, rename) so a killed run or a full disk never
leaves a torn checkpoint."""
from __future__ import annotations

from pathlib import Path

import torch

from ..core.config import Config
from ..core.domain import BEHAVIORS
from ..core.errors import NavplanError
from ..core.files import write_atomic
from ..data.batch import _VOCAB_FIELDS, Vocabs
from ..data.vocab import EOS, PAD
from ..decode import DecodeSpec
from ..decode.dispatch import BEAM_SETTINGS
from ..model.translator import Translator


def save_atomic(obj, path: str | Path) -> None:
    write_atomic(path, lambda f: torch.save(obj, f))


def model_state(model: Translator, manifest: dict, **extra) -> dict:
    return {"format": "navplan-1", "weights": model.state_dict(), "config": model.config.to_dict(),
            "vocabs": model.vocabs.to_dict(), "manifest": manifest, **extra}


def decode_settings(ckpt: dict) -> dict:
    """The beam settings a checkpoint records as chosen on dev (``ckpt["decoding"]``, written
    by scripts/bundle_model.py from the reproduction that tuned them): what the checkpoint's
    beam rows were measured with, so every interface decodes with them unless told otherwise.
    {} where it records none (the config.DEFAULT_* settings apply)."""
    recorded = ckpt.get("decoding") or {}
    settings = {k: recorded[k] for k in BEAM_SETTINGS if k in recorded}
    DecodeSpec("beam", **settings)   # a corrupt record: NavplanError naming the value
    return settings


def read_checkpoint(path: str | Path, map_location="cpu") -> dict:
    """The checkpoint's contents. Only tensors and plain containers are unpickled
    (``weights_only=True``): a model file from a stranger cannot run code."""
    path = Path(path)
    if path.is_dir():
        raise NavplanError("is a directory, not a model checkpoint (a run directory holds "
                           "best.pt and last.pt: give one of them)", file=str(path))
    if not path.is_file():
        raise NavplanError("model checkpoint not found", file=str(path))
    try:
        ckpt = torch.load(path, map_location=map_location, weights_only=True)
    except Exception as e:  # a torn, foreign or code-carrying file: say so, no pickle traceback
        raise NavplanError(f"not a navplan checkpoint ({type(e).__name__})", file=str(path)) from None
    if not isinstance(ckpt, dict) or ckpt.get("format") != "navplan-1":
        raise NavplanError("not a navplan checkpoint", file=str(path))
    for key, what in (("weights", "its weights"), ("config", "the settings it was built with"),
                      ("vocabs", "its vocabularies")):
        if not isinstance(ckpt.get(key), dict):
            raise NavplanError(f"a broken checkpoint: no {key!r} ({what})", file=str(path))
    return ckpt


def load_checkpoint(path: str | Path, map_location="cpu") -> tuple[Translator, dict]:
    """The model a checkpoint holds, checked against its own config first: a config that does
    not make its weights (another architecture or size), a vocabulary that is not one, or a
    weight that is NaN or infinite (a diverged run) is a one-line NavplanError naming the file,
    never a torch traceback or a plan of <pad> with confidence NaN."""
    ckpt = read_checkpoint(path, map_location)
    model = _model_for(ckpt, str(path))
    model.load_state_dict(ckpt["weights"])
    model.eval()
    return model, ckpt


def _model_for(ckpt: dict, path: str) -> Translator:
    """An untrained model of the checkpoint's config and vocabularies whose every parameter has
    the shape of the checkpoint's weight of the same name, the weights finite; else raises."""
    def bad(why: str) -> NavplanError:
        return NavplanError(f"a broken checkpoint: {why}", file=path)
    try:
        # Checkpoints from before the layout graphs were trained on coarse, all-plans graphs.
        config = Config.from_dict({"graphs": "coarse", "protocol": "all-plans",
                                   **ckpt["config"]})
    except NavplanError as e:
        raise bad(f"its config: {e}") from None
    except (TypeError, ValueError) as e:
        raise bad(f"its config: {e}") from None
    vocabs = _vocabs_of(ckpt["vocabs"], bad)
    weights = ckpt["weights"]
    for name, w in weights.items():
        if not isinstance(w, torch.Tensor):
            raise bad(f"weight {name} is a {type(w).__name__}, not a tensor")
        if w.is_floating_point() and not bool(torch.isfinite(w).all()):
            raise bad(f"weight {name} holds NaN or infinite values (a training run that "
                      "diverged)")
    glove = weights.get("instruction_encoder.glove")
    if glove is None or glove.dim() != 2 or glove.shape[0] != len(vocabs.words):
        raise bad(f"its word vectors (instruction_encoder.glove) do not fit its "
                  f"{len(vocabs.words)}-word vocabulary")
    try:
        model = Translator(config, vocabs, torch.zeros_like(glove),
                           torch.zeros(glove.shape[0]))
    except Exception as e:   # a config value the model cannot be built with
        raise bad(f"its config does not make a model ({type(e).__name__}: {e})") from None
    made = model.state_dict()
    shape = (f"{config.model}, hidden {config.hidden}"
             + (f", {config.heads} heads" if config.model == "multihead" else ""))
    missing = [k for k in made if k not in weights]
    extra = [k for k in weights if k not in made]
    if missing or extra:
        names = ", ".join((missing or extra)[:3]) + (" ..." if len(missing or extra) > 3 else "")
        raise bad(f"its weights are not those of its config ({shape}): "
                  + (f"{len(missing)} missing ({names})" if missing
                     else f"{len(extra)} the config has no place for ({names})"))
    for k, t in made.items():
        if tuple(weights[k].shape) != tuple(t.shape):
            raise bad(f"its weights are not those of its config ({shape}): {k} is "
                      f"{list(weights[k].shape)}, the config makes {list(t.shape)}")
    return model


def _vocabs_of(d: dict, bad) -> Vocabs:
    """The checkpoint's vocabularies, each a list of distinct strings; behaviors navplan's."""
    for k in _VOCAB_FIELDS:
        v = d.get(k)
        itos = v.get("itos") if isinstance(v, dict) else None
        if not isinstance(itos, list) or not all(isinstance(s, str) for s in itos):
            raise bad(f"its {k} vocabulary is missing or not a list of strings")
        if len(set(itos)) != len(itos):
            raise bad(f"its {k} vocabulary lists a word twice")
    if d["behaviors"]["itos"] != [PAD, EOS, *BEHAVIORS]:
        raise bad("its behaviors vocabulary is not navplan's (<pad>, <eos>, then "
                  f"{' '.join(BEHAVIORS)})")
    try:
        return Vocabs.from_dict(d)
    except (TypeError, ValueError, KeyError) as e:
        raise bad(f"its vocabularies: {type(e).__name__}: {e}") from None
