"""A checkpoint is checked against its own config before its weights are loaded: a config
that does not make its weights (another architecture, another size), vocabularies that are
missing or broken, and NaN or infinite weights are each one line naming the file, on every
interface that loads a model (the API, and so the CLI, the service and the ROS node). They
were RuntimeError and KeyError tracebacks, and NaN weights a plan of 30 <pad> with exit 0 and
"confidence": NaN (which is not JSON)."""
from __future__ import annotations

import contextlib
import copy
import io

import pytest
import torch
from hypothesis import HealthCheck, given, settings, strategies as st

from navplan.api import Navigator
from navplan.core.errors import NavplanError
from conftest import EXAMPLES, tiny_checkpoint

FLOOR = str(EXAMPLES / "floor.json")


def _first_weight(d):
    return next(k for k, w in d["weights"].items() if isinstance(w, torch.Tensor) and w.dim() >= 2)


def _fill(value):
    def corrupt(d, rng):
        names = [k for k, w in d["weights"].items()
                 if isinstance(w, torch.Tensor) and w.is_floating_point()]
        k = names[rng.randrange(len(names))]
        w = d["weights"][k].clone().reshape(-1)
        w[rng.randrange(w.numel())] = value
        d["weights"][k] = w.reshape(d["weights"][k].shape)
    return corrupt


def _reshape(d, rng):
    k = _first_weight(d)
    d["weights"][k] = torch.zeros(d["weights"][k].shape[0] + 1, *d["weights"][k].shape[1:])


def _drop_weight(d, rng):
    names = sorted(d["weights"])
    del d["weights"][names[rng.randrange(len(names))]]


# corruption -> what the message says
CORRUPTIONS = {
    "baseline config": (lambda d, rng: d["config"].update(model="baseline"),
                        "not those of its config (baseline"),
    "hidden 4": (lambda d, rng: d["config"].update(hidden=4), "the config makes"),
    "hidden 16": (lambda d, rng: d["config"].update(hidden=16), "the config makes"),
    "no vocabs": (lambda d, rng: d.pop("vocabs"), "no 'vocabs'"),
    "no config": (lambda d, rng: d.pop("config"), "no 'config'"),
    "no weights": (lambda d, rng: d.pop("weights"), "no 'weights'"),
    "vocab without nodes": (lambda d, rng: d["vocabs"].pop("nodes"), "nodes vocabulary"),
    "a word twice": (lambda d, rng: d["vocabs"]["words"]["itos"].insert(2, "go"),
                     "lists a word twice"),
    "a word less": (lambda d, rng: d["vocabs"]["words"]["itos"].pop(), "word vectors"),
    "behaviors reordered": (lambda d, rng: d["vocabs"]["behaviors"]["itos"].reverse(),
                            "behaviors vocabulary"),
    "NaN weight": (_fill(float("nan")), "NaN or infinite"),
    "infinite weight": (_fill(float("inf")), "NaN or infinite"),
    "a weight reshaped": (_reshape, "the config makes"),
    "a weight missing": (_drop_weight, "not those of its config"),
    "a weight too many": (lambda d, rng: d["weights"].update(extra=torch.zeros(2)),
                          "has no place for (extra)"),
    "a weight not a tensor": (lambda d, rng: d["weights"].update(extra=[1, 2]), "not a tensor"),
    "bad config value": (lambda d, rng: d["config"].update(hidden="x"), "its config"),
    "unknown config key": (lambda d, rng: d["config"].update(colour=1), "unknown config key"),
}


@pytest.fixture(scope="module")
def good(tmp_path_factory):
    path = tiny_checkpoint(tmp_path_factory.mktemp("m") / "good.pt")
    return torch.load(path, weights_only=True)


@settings(max_examples=60, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(names=st.lists(st.sampled_from(sorted(CORRUPTIONS)), min_size=1, max_size=3,
                      unique=True),
       seed=st.integers(0, 2**16))
def test_every_broken_checkpoint_is_one_line_naming_the_file(good, tmp_path, names, seed):
    import random
    rng = random.Random(seed)
    d = copy.deepcopy(good)
    for name in names:
        try:
            CORRUPTIONS[name][0](d, rng)
        except (KeyError, StopIteration, AttributeError):   # an earlier corruption removed what this one breaks
            pass
    path = tmp_path / f"broken-{seed}.pt"
    torch.save(d, path)
    with pytest.raises(NavplanError) as e:
        Navigator.load(path)
    msg = str(e.value)
    assert msg.startswith(f"{path}: a broken checkpoint: ") and "\n" not in msg, msg
    if len(names) == 1:
        assert CORRUPTIONS[names[0]][1] in msg, msg


@pytest.mark.parametrize("name", ["baseline config", "hidden 16", "no vocabs", "NaN weight"])
def test_the_cli_says_it_in_one_line_and_prints_no_plan(good, tmp_path, name):
    import random
    from navplan.apps.cli import main
    d = copy.deepcopy(good)
    CORRUPTIONS[name][0](d, random.Random(0))
    path = tmp_path / "broken.pt"
    torch.save(d, path)
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = main(["translate", "--model", str(path), "--map", FLOOR, "--start", "O-0",
                   "--json", "go out of the office and turn left"])
    assert rc == 2 and out.getvalue() == ""
    assert err.getvalue().count("\n") == 1 and str(path) in err.getvalue()
    assert CORRUPTIONS[name][1] in err.getvalue()


def test_a_good_checkpoint_still_loads(good, tmp_path):
    path = tmp_path / "good.pt"
    torch.save(good, path)
    r = Navigator.load(path).translate("go out of the office and turn left", FLOOR, "O-0")
    assert r.confidence == r.confidence      # not NaN


def test_config_is_grouped_by_concept_and_old_flat_configs_still_load(tmp_path):
    """Each Config field belongs to one group of CONFIG_GROUPS; a config reads back from its
    groups and from the flat dict every checkpoint records (the bundled one included)."""
    import dataclasses
    import json
    from navplan.translate.checkpoint import load_checkpoint
    from navplan.core.config import CONFIG_GROUPS, Config
    from navplan.core.paths import BUNDLED_MODEL
    assert {f.metadata["group"] for f in dataclasses.fields(Config)} == set(CONFIG_GROUPS)
    c = Config(hidden=64, lr=0.01, graphs="coarse", vocab="glove", names=True)
    grouped = c.grouped()
    assert list(grouped) == list(CONFIG_GROUPS) and grouped["network"]["hidden"] == 64
    assert Config.from_dict(grouped) == Config.from_dict(c.to_dict()) == c
    path = tmp_path / "c.json"
    path.write_text(json.dumps({"network": {"hidden": 64}, "lr": 0.01}))
    assert Config.read_file(path) == {"hidden": 64, "lr": 0.01}
    with pytest.raises(NavplanError, match="config group network holds lr"):
        Config.from_dict({"network": {"lr": 0.01}})
    with pytest.raises(NavplanError, match="unknown config key"):
        Config.from_dict({"training": {"learning_rate": 0.01}})
    # the bundled checkpoint's config is flat: it loads, and so does a flat config older than
    # several fields (one recorded before names and complete floors existed)
    model, ckpt = load_checkpoint(BUNDLED_MODEL)
    assert "network" not in ckpt["config"]
    assert Config.from_dict(model.config.grouped()) == model.config
    older = {k: v for k, v in ckpt["config"].items()
             if k not in ("names", "name_landmarks", "complete_floors", "complete_ratio",
                       "rename_ids")}
    assert Config.from_dict(older).names is False
