"""Where a model runs: ``--device cpu | cuda | auto`` (auto: CUDA when present).

Every command that runs a model takes the flag; the API takes the same names (or
``cuda:N``). CPU is the default: the project never needs a GPU, and the results in
``results/`` were measured on CPUs. A model's tensors, its batches (``make_batch(...,
device=...)``, the one place a batch moves) and every tensor a decoder makes live on the
model's device.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

from .config import threads_problem
from .errors import NavplanError

if TYPE_CHECKING:
    import torch
# torch is imported where a device is resolved or set, not with the flags' choices: building
# a command's --device flag must not cost the seconds of importing it

DEVICES = ("cpu", "cuda", "auto")     # the --device choices
DEFAULT_DEVICE = "cpu"


def resolve_device(name: str | torch.device | None = None) -> torch.device:
    """``name`` (one of DEVICES, or ``cuda:N``; None: DEFAULT_DEVICE) -> a torch device that is
    there; an unavailable CUDA is a NavplanError saying what to use instead."""
    import torch    # here, not at the top: see above
    if isinstance(name, torch.device):
        name = str(name)
    name = DEFAULT_DEVICE if name is None else name
    if name == "auto":
        return torch.device("cuda" if torch.cuda.is_available() else "cpu")
    try:
        device = torch.device(name)
    except (RuntimeError, TypeError):
        device = None
    if device is None or device.type not in ("cpu", "cuda"):
        raise NavplanError(f"unknown device (expected one of {', '.join(DEVICES)} or cuda:N)",
                           token=str(name))
    if device.type == "cuda":
        if not torch.cuda.is_available():
            why = "this torch is built without CUDA" if torch.version.cuda is None else \
                "no CUDA device is visible"
            raise NavplanError(f"device {name} is not available ({why}): use --device cpu, or "
                               "--device auto for CUDA only where there is one")
        if device.index is not None and device.index >= torch.cuda.device_count():
            raise NavplanError(f"device {name} is not available ({torch.cuda.device_count()} "
                               "CUDA device(s))")
    return device


def device_of(model) -> torch.device:
    """The device a model (or an ensemble, navplan.decode.Ensemble) holds its weights on."""
    return next(model.parameters()).device


def set_threads(n: int | None) -> None:
    """Run torch on ``n`` threads (config.THREADS, the one rule for every --threads); None
    leaves torch's own choice."""
    if n is None:
        return
    why = threads_problem(n)
    if why:
        raise NavplanError(f"threads {why}, not {n!r}")
    import torch    # here, not at the top: see above
    torch.set_num_threads(n)
