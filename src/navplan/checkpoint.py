"""Checkpoints hold everything needed to use or resume a model: weights, config, vocabularies,
the data manifest (original or rebuilt graphs) and, for resuming, optimizer and RNG state.
Writes are atomic (navplan.files: temp file, fsync, rename) so a killed run or a full disk never
leaves a torn checkpoint."""
from __future__ import annotations

from pathlib import Path

import torch

from .config import Config
from .data.batch import Vocabs
from .errors import NavplanError
from .files import write_atomic
from .model.translator import Translator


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
    from .decode import DecodeSpec
    from .decode.dispatch import BEAM_SETTINGS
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
    return ckpt


def load_checkpoint(path: str | Path, map_location="cpu") -> tuple[Translator, dict]:
    ckpt = read_checkpoint(path, map_location)
    # Checkpoints from before the layout graphs were trained on coarse, all-plans graphs.
    config = Config.from_dict({"graphs": "coarse", "protocol": "all-plans", **ckpt["config"]})
    vocabs = Vocabs.from_dict(ckpt["vocabs"])
    glove = ckpt["weights"]["instruction_encoder.glove"]
    model = Translator(config, vocabs, torch.zeros_like(glove),
                       torch.zeros(glove.shape[0]))
    model.load_state_dict(ckpt["weights"])
    model.eval()
    return model, ckpt
