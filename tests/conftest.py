"""What the tests share: tiny hand-made worlds and the helpers that build on them.

Test modules import the helpers by name (``from conftest import tiny_checkpoint``) instead of
from each other; ``glove`` is a fixture for every module.

- the tiny world of the model tests: two maps, six examples whose behaviors follow their
  words (learnable), a GloVe file for most of their words, a small Config;
- a tiny dataset on disk in the Zang et al. format (``write_tiny``);
- a random-weight checkpoint that knows the example map (``tiny_checkpoint``);
- the real server on a free port (``live_server``).
"""
from __future__ import annotations

import socket
import subprocess
import sys
import time
from pathlib import Path

import httpx
import numpy as np
import pytest
import torch

from navplan.core.config import Config
from navplan.data.batch import make_batch
from navplan.data.dataset import Dataset, Example
from navplan.data.tokenize import tokenize
from navplan.experiments.train import batch_items
from navplan.maps.graph import Map, Triplet
from navplan.model.factory import build_vocabs, new_model

# ------------------------------------------------------------------------- the tiny world

# Two maps; the second is larger, so it pads the first in a shared batch.
MAP_A = [("O-1", "ool", "C-1"), ("O-1", "oor", "C-2"), ("C-1", "cf", "C-2"),
         ("C-2", "cf", "C-1"), ("C-2", "rt", "C-3"), ("C-1", "lt", "C-3"), ("C-3", "ior", "R-1"),
         ("C-3", "iol", "K-1"), ("R-1", "oor", "C-3"), ("K-1", "ool", "C-3")]
MAP_B = [("O-2", "ool", "C-1"), ("C-1", "cf", "C-2"), ("C-2", "cf", "C-3"), ("C-3", "lt", "H-1"),
         ("H-1", "chl", "C-4"), ("H-1", "chr", "C-5"), ("H-1", "chs", "C-6"),
         ("C-4", "iol", "B-1"), ("C-5", "ior", "L-1"), ("C-6", "oio", "R-2"),
         ("C-2", "sp", "C-7"), ("C-7", "ior", "O-3"), ("O-3", "ool", "C-7"),
         ("B-1", "oor", "C-4"), ("L-1", "ool", "C-5"), ("R-2", "oio", "C-6")]

# (map, instruction, plan); behaviors follow the instruction's words, so they are learnable.
RAW = [
    ("mapA", "exit the office and turn left then follow the corridor",
     "O-1 ool C-1 cf C-2"),
    ("mapA", "exit to the right , turn right and enter the room on the right",
     "O-1 oor C-2 rt C-3 ior R-1"),
    ("mapA", "go out left , turn left and go into the kitchen on your left",
     "O-1 ool C-1 lt C-3 iol K-1"),
    ("mapB", "leave the office left , walk down the hall twice and turn left into the big hall "
             "then cross it to the left and enter the bathroom on the left",
     "O-2 ool C-1 cf C-2 cf C-3 lt H-1 chl C-4 iol B-1"),
    ("mapB", "leave left , go down the corridor , go straight and enter the office on the right",
     "O-2 ool C-1 cf C-2 sp C-7 ior O-3"),
    ("mapB", "leave the office left , follow the corridor two times , turn left at the hall , "
             "cross it straight and enter the room across",
     "O-2 ool C-1 cf C-2 cf C-3 lt H-1 chs C-6 oio R-2"),
]

GLOVE_WORDS = sorted({t for _, instr, _ in RAW for t in tokenize(instr)} - {"kitchen", "twice"})


def tiny_maps() -> dict[str, Map]:
    return {name: Map([Triplet(*t) for t in trips], name=name)
            for name, trips in (("mapA", MAP_A), ("mapB", MAP_B))}


def tiny_dataset(dev: bool = True) -> Dataset:
    """The six examples above as train (and as dev, for selection)."""
    maps = tiny_maps()
    splits = ("train", "dev") if dev else ("train",)
    examples = {}
    for split in splits:
        exs = []
        for i, (map_id, instr, answer) in enumerate(RAW):
            plan = answer.split()
            exs.append(Example(split, i, instr, tokenize(instr), map_id, plan[0], plan[-1], plan))
        examples[split] = exs
    return Dataset(Path("tiny"), examples, maps, {"graphs": "rebuilt", "tiny": True})


def write_glove(path: Path, dim: int = 8) -> Path:
    """A GloVe .txt for most words of the tiny instructions (a few stay out: trained vectors)."""
    rng = np.random.default_rng(0)
    lines = [w + " " + " ".join(f"{x:.4f}" for x in rng.normal(size=dim)) for w in GLOVE_WORDS]
    path.write_text("\n".join(lines) + "\n")
    return path


def tiny_config(glove: Path, **kw) -> Config:
    base = dict(hidden=16, heads=2, dropout=0.0, batch_size=4, epochs=2, glove=str(glove),
                lr=1e-2, threads=1)
    base.update(kw)
    return Config(**base)


def build(glove, model="multihead", **kw):
    ds = tiny_dataset()
    cfg = tiny_config(glove, model=model, **kw)
    vocabs = build_vocabs(ds)
    return ds, new_model(cfg, vocabs, quiet=True)


def location_read_case(glove):
    """A model that reads where its walk is (location_input), in eval mode, a four-step map
    and three frontiers on it (a corridor slot, a room, two nodes at once): what the tests of
    the decoder's location reads read."""
    from navplan.maps.graph import Map, Triplet
    _, model = build(glove, location_input=True)
    model.eval()
    m = Map([Triplet("O-0", "ool", "C-1 nt O-0 E"), Triplet("C-1 nt O-0 E", "cf", "C-1 nt O-1 E"),
             Triplet("C-1 nt O-1 E", "iol", "O-1"), Triplet("C-1 nt O-1 E", "cf", "C-1 nt O-2 E")])
    frontiers = (frozenset({"C-1 nt O-1 E"}), frozenset({"O-1"}),
                 frozenset({"O-0", "C-1 nt O-0 E"}))
    return model, m, frontiers


def batch_of(ds, model, idx, with_targets=True):
    exs = ds.examples["train"]
    return make_batch(batch_items(exs, ds.maps, idx, with_targets), model.vocabs)


def overfit(model, batch, steps: int = 300, lr: float = 1e-2) -> float:
    """Train ``model`` on ``batch`` alone until its loss is under 0.01 (or ``steps`` run out);
    the last loss."""
    opt = torch.optim.Adam(model.parameters(), lr=lr)
    model.train()
    for step in range(steps):
        logits = model(batch)
        loss = torch.nn.functional.cross_entropy(logits.reshape(-1, logits.shape[-1]),
                                                 batch.targets.reshape(-1), ignore_index=0)
        opt.zero_grad()
        loss.backward()
        opt.step()
        if step % 25 == 24 and loss.item() < 0.01:
            break
    return loss.item()


def run_threads(target, n: int = 8, switch_interval: float = 1e-5) -> None:
    """``target(k)`` on ``n`` threads at once, the interpreter switching between them every
    ``switch_interval`` seconds (often, so races show up within one run)."""
    import threading
    old = sys.getswitchinterval()
    sys.setswitchinterval(switch_interval)
    try:
        threads = [threading.Thread(target=target, args=(k,)) for k in range(n)]
        for th in threads:
            th.start()
        for th in threads:
            th.join()
    finally:
        sys.setswitchinterval(old)


@pytest.fixture(scope="session")
def glove(tmp_path_factory):
    return write_glove(tmp_path_factory.mktemp("glove") / "tiny.txt")


# ------------------------------------------------------------------------- a dataset on disk

# Two maps; map1's plans overlap so its rebuilt graph has an ambiguous "cf" step from C-2.
TINY = {
    "train": [("Go out, turn left. Room-0 is on the right.", "O-3 ool C-2 cf C-3 ior R-0", "map1_O-3_R-0_huge.png"),
              ("Leave office-3 and go straight.", "O-3 ool C-2 cf C-2 cf C-3 ior R-0", "map1_O-3_R-0_huge.png"),
              ("Exit and enter the room across.", "R-1 oio O-4", "map2_R-1_O-4_huge.png")],
    "dev": [("Go out and turn left.", "O-3 ool C-2", "map1_O-3_C-2_huge.png")],
    "test": [("Exit the room and enter the office across.", "R-1 oio O-4", "map2_R-1_O-4_huge.png")],
    "test_diff_maps": [("Turn right at the corridor then enter the lab.", "O-1 oor C-1 rt C-4 iol L-2",
                        "map9_O-1_L-2_huge.png")],
}


def write_tiny(root: Path, data=TINY, graphs: dict | None = None) -> Path:
    root.mkdir(parents=True, exist_ok=True)
    for split, rows in data.items():
        for ext, col in (("instruction", 0), ("answer", 1), ("mapname", 2)):
            (root / f"{split}.{ext}").write_text("".join(r[col] + "\n" for r in rows))
        if graphs is not None:
            (root / f"{split}.graph").write_text(
                "".join(graphs[r[2].split("_")[0]] + "\n" for r in rows))
    return root


# ------------------------------------------------------------------------- hostile map files

def alias_bomb(levels: int = 9, width: int = 9, key: str = "corridors") -> str:
    """A "billion laughs" YAML map: each level is a list of ``width`` aliases to the level
    below, so a few hundred bytes expand to width**levels strings."""
    lines = ["a0: &a0 [" + ", ".join(["lol"] * width) + "]"]
    for i in range(1, levels):
        lines.append(f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * width) + "]")
    return "\n".join(lines + [f"{key}: *a{levels - 1}"]) + "\n"


# big_layout, big_layout_yaml: in the package, for scripts/big_maps.py too
from navplan.maps.big import big_layout, big_layout_yaml  # noqa: E402,F401


# ------------------------------------------------------------------------- a tiny checkpoint

EXAMPLES = Path(__file__).resolve().parent.parent / "src" / "navplan" / "examples"
WORDS = ("go out of the office and turn left right walk down corridor enter room on your "
         "kitchen hall cross straight . , then first second").split()


def tiny_checkpoint(path: Path, model: str = "multihead", seed: int = 0) -> Path:
    """A random-weight checkpoint whose vocabulary knows the example map (fast; no GloVe)."""
    from navplan.translate.checkpoint import model_state, save_atomic
    from navplan.core.config import Config
    from navplan.data.batch import Vocabs
    from navplan.maps.mapfile import load_map
    from navplan.model.translator import Translator
    m = load_map(EXAMPLES / "floor.json")
    vocabs = Vocabs.build([WORDS], [m])
    torch.manual_seed(seed)
    cfg = Config(model=model, hidden=8, heads=2, dropout=0.0, max_decode_len=6, epochs=1)
    net = Translator(cfg, vocabs, torch.randn(len(vocabs.words), 10),
                     torch.zeros(len(vocabs.words), dtype=torch.bool))
    save_atomic(model_state(net, {"graphs": "rebuilt"}, epoch=0), path)
    return path


# ------------------------------------------------------------------------- the server

def run_cli(argv):
    """(exit code, stderr) of `navplan argv` run in this process; any exception other than
    argparse's SystemExit propagates and fails the test (it would be a traceback)."""
    import contextlib
    import io

    from navplan.apps.cli import main
    err = io.StringIO()
    threads = torch.get_num_threads()
    try:
        with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
            try:
                code = main(argv)
            except SystemExit as e:
                code = e.code
    finally:
        torch.set_num_threads(threads)   # translate/bench set torch's threads in-process
    return code, err.getvalue()


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def live_server(args: list[str], start_timeout: float):
    """Run `navplan serve ARGS --port <free>` until the generator is closed; yield its URL once
    /healthz answers. A loaded 2-core machine can take minutes to import torch, hence the
    generous ``start_timeout`` (an upper bound, not a wait)."""
    port = free_port()
    proc = subprocess.Popen([sys.executable, "-m", "navplan.apps.cli", "serve", *args, "--port",
                             str(port)], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    url = f"http://127.0.0.1:{port}"
    deadline = time.time() + start_timeout
    while True:
        if proc.poll() is not None:
            pytest.fail("server exited: " + proc.stderr.read().decode()[-2000:])
        try:
            if httpx.get(url + "/healthz", timeout=1).status_code == 200:
                break
        except httpx.HTTPError:
            pass
        if time.time() > deadline:
            proc.kill()
            pytest.fail("server did not start")
        time.sleep(0.2)
    yield url
    proc.terminate()
    try:
        proc.wait(10)
    except subprocess.TimeoutExpired:
        proc.kill()




# ------------------------------------------------------------------------- answers

def cli_and_http_answers(model: Path, instruction: str, start: str, **request) -> dict:
    """The same request as `navplan translate --json` prints it and as POST /translate
    answers it (in-process, on the example floor): {"cli": ..., "http": ...}."""
    import contextlib
    import io
    import json

    from fastapi.testclient import TestClient

    from navplan.api import Navigator
    from navplan.apps.cli import main
    from navplan.apps.http.serve import create_app
    floor = EXAMPLES / "floor.json"
    out = io.StringIO()
    threads = torch.get_num_threads()   # the CLI sets its own (--threads 1): put it back
    try:
        with contextlib.redirect_stdout(out):
            decoder = ["--decoder", request["decoder"]] if "decoder" in request else []
            assert main(["translate", "--model", str(model), "--map", str(floor), "--start",
                         start, "--json", *decoder, instruction]) == 0
    finally:
        torch.set_num_threads(threads)
    # the service as `navplan serve` runs it, on one thread like the CLI (float sums over
    # another thread count differ in their last bits), the caller's count put back after
    try:
        torch.set_num_threads(1)
        with TestClient(create_app(Navigator.load(model, threads=None), {"floor": floor})) as c:
            r = c.post("/translate", json={"instruction": instruction, "map": "floor",
                                           "start": start, **request})
            assert r.status_code == 200, r.text
    finally:
        torch.set_num_threads(threads)
    return {"cli": json.loads(out.getvalue()), "http": r.json()}


def doc_commands(page: str, heading: str) -> list[tuple[list[str], str]]:
    """A doc section's worked example: each ```sh block (one `navplan ...` command, lines
    joined at their backslashes) as argv without `navplan`, with the output block after it."""
    import re
    import shlex
    text = (Path(__file__).resolve().parent.parent / "docs" / page).read_text(encoding="utf-8")
    section = text.split(f"\n## {heading}\n", 1)[1].split("\n## ", 1)[0]
    out = []
    for command, shown in re.findall(r"```sh\n([^`]*?)```\n\n```\n([^`]*?)```", section):
        argv = shlex.split(command.replace("\\\n", " "))
        assert argv[0] == "navplan", command
        out.append((argv[1:], shown))
    return out
