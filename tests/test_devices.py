"""--device (navplan.core.devices): cpu and auto work everywhere, and a CUDA that is not there is a
one-line error, never a traceback. The machines that run these tests have no GPU; where one
is, auto takes it and the plans must still be the CPU's."""
from __future__ import annotations

import contextlib
import io
import json

import pytest
import torch

from navplan.apps.cli import main
from navplan.core.devices import DEVICES, device_of, resolve_device
from navplan.core.errors import NavplanError

from conftest import EXAMPLES, tiny_checkpoint, tiny_dataset, write_glove

FLOOR = str(EXAMPLES / "floor.json")
TEXT = "go out of the office and turn left then walk down the corridor"


def run_cli(argv) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    threads = torch.get_num_threads()
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            try:
                code = main(argv)
            except SystemExit as e:   # argparse's refusals
                code = e.code
    finally:
        torch.set_num_threads(threads)
    return code, out.getvalue(), err.getvalue()


@pytest.fixture
def no_cuda(monkeypatch):
    monkeypatch.setattr(torch.cuda, "is_available", lambda: False)


def test_resolve_device():
    assert resolve_device("cpu") == torch.device("cpu") == resolve_device(None)
    assert resolve_device("auto").type == ("cuda" if torch.cuda.is_available() else "cpu")
    assert DEVICES == ("cpu", "cuda", "auto")
    for bad in ("tpu", "gpu", "cuda:x", ""):
        with pytest.raises(NavplanError, match="unknown device"):
            resolve_device(bad)


def test_unavailable_cuda_is_named(no_cuda):
    for name in ("cuda", "cuda:0"):
        with pytest.raises(NavplanError, match=f"device {name} is not available.*--device cpu"):
            resolve_device(name)
    assert resolve_device("auto") == torch.device("cpu")


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    return str(tiny_checkpoint(tmp_path_factory.mktemp("dev") / "tiny.pt"))


@pytest.mark.parametrize("decoder", ["masked", "beam", "greedy", "masked-zang"])
def test_translate_on_cpu_and_auto_gives_the_default_plan(tiny, decoder):
    base = ["translate", "--model", tiny, "--map", FLOOR, "--start", "O-0", "--json",
            "--decoder", decoder, TEXT]
    code, default, _ = run_cli(base)
    assert code == 0
    for device in ("cpu", "auto"):
        code, out, err = run_cli(base + ["--device", device])
        assert code == 0, err
        got, want = json.loads(out), json.loads(default)
        assert got["behaviors"] == want["behaviors"]
        assert got["confidence"] == pytest.approx(want["confidence"], rel=1e-4)


def test_translate_on_a_missing_cuda_is_one_line(tiny, no_cuda):
    code, out, err = run_cli(["translate", "--model", tiny, "--map", FLOOR, "--start", "O-0",
                              "--device", "cuda", TEXT])
    assert code == 2 and out == ""
    assert err.startswith("navplan: error: device cuda is not available") and err.count("\n") == 1
    code, _, err = run_cli(["translate", "--model", tiny, "--map", FLOOR, "--start", "O-0",
                            "--device", "tpu", TEXT])
    assert code == 2 and "invalid choice: 'tpu'" in err


def test_navigator_reports_its_device(tiny):
    from navplan.api import Navigator
    nav = Navigator.load(tiny, device="auto")
    assert nav.device == device_of(nav.model) == resolve_device("auto")
    assert nav.info["device"] == str(nav.device) and nav.fork().device == nav.device


@pytest.fixture
def train_cli(tmp_path, monkeypatch):
    import navplan.data.dataset
    monkeypatch.setattr(navplan.data.dataset, "load_dataset",
                        lambda data=None, **kw: tiny_dataset())
    glove = write_glove(tmp_path / "glove.txt")
    return ["train", "--glove", str(glove), "--hidden", "16", "--heads", "2", "--batch-size",
            "4", "--dropout", "0", "--lr", "0.01", "--threads", "1", "--epochs", "1"]


def test_train_on_cpu_and_auto(train_cli, tmp_path):
    from navplan.translate.checkpoint import load_checkpoint
    weights = {}
    for device in ("cpu", "auto"):
        out = tmp_path / device
        code, _, err = run_cli(train_cli + ["--out", str(out), "--device", device])
        assert code == 0, err
        model, ckpt = load_checkpoint(out / "best.pt")
        weights[device] = ckpt["weights"]
        assert "device" not in ckpt["config"]   # not part of the experiment: resumable anywhere
    if not torch.cuda.is_available():   # the same device: the same run
        for k, v in weights["cpu"].items():
            assert torch.equal(v, weights["auto"][k]), k


def test_train_on_a_missing_cuda_stops_before_anything_is_written(train_cli, tmp_path, no_cuda):
    out = tmp_path / "run"
    code, _, err = run_cli(train_cli + ["--out", str(out), "--device", "cuda"])
    assert code == 2 and err.startswith("navplan: error: device cuda is not available")
    assert err.count("\n") == 1 and not out.exists()


@pytest.mark.parametrize("command", [["serve"], ["ros"], ["evaluate", "--model", "m.pt"],
                                     ["demo"], ["show", "x", "--map", "m", "--start", "s",
                                                "--out", "o"]])
def test_the_other_model_commands_take_the_flag(command):
    from navplan.apps.cli import build_parser
    args = build_parser().parse_args(command + ["--device", "auto"])
    assert args.device == "auto"
    assert build_parser().parse_args(command).device == "cpu"
