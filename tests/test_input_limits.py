"""No input is slow by its shape: an instruction's length limits (characters, tokens, word
length) are checked before the work whose cost grows with them, on every interface (the ROS
node's: tests/test_ros.py), and tokenizing is linear in the text.

One long word used to take minutes: the tokenizer's ``([a-z]+)-?(\\d+)`` rescanned a run of
letters from each of its positions (10,000 letters: 5.7 s; 100,000: minutes)."""
from __future__ import annotations

import contextlib
import io
import json
import re
import time

import pytest
from hypothesis import given, settings, strategies as st

from navplan.api import MAX_CHARS, MAX_TOKENS, MAX_WORD_CHARS, Navigator
from navplan.core.errors import NavplanError
from navplan.data.tokenize import TYPO_FIXES, _PRE_FIXES, _TOKEN, normalize, tokenize
from conftest import EXAMPLES, tiny_checkpoint

FLOOR = str(EXAMPLES / "floor.json")
BUDGET_S = 2.0              # the most any interface may take to refuse or translate one of these
ONE_MB_WORD = "a" * 1_000_000
MIXED = ("Leave office-12, turn left; go 3 doors down the hall (past K-1) and enter! " * 1400
         )[:100_000]


@pytest.fixture(scope="module")
def model(tmp_path_factory):
    return tiny_checkpoint(tmp_path_factory.mktemp("m") / "tiny.pt")


@pytest.fixture(scope="module")
def nav(model):
    return Navigator.load(model, threads=None)


def timed(fn, *args, **kw):
    t0 = time.perf_counter()
    out = fn(*args, **kw)
    return out, time.perf_counter() - t0


# ------------------------------------------------------------------------ the tokenizer

def _reference_tokenize(text: str) -> list[str]:
    """The tokenizer as it was (Zang et al.'s rules with the quadratic pattern): the linear one
    must give the same tokens on every text."""
    s = normalize(text).lower()
    for pattern, repl in _PRE_FIXES:
        s = pattern.sub(repl, s)
    s = re.sub(r"([a-z]+)-?(\d+)", r"\1 \2", s)
    out = []
    for tok in _TOKEN.findall(s):
        out.extend(TYPO_FIXES.get(tok, tok).split())
    return out


@settings(max_examples=400, deadline=None)
@given(st.lists(st.sampled_from(list("ao1-2 O.,é\u200b\u0663ж") + ["office-", "hall-o", "rom",
                                                                    "-o", "Office12"]),
                max_size=30))
def test_the_linear_tokenizer_gives_the_same_tokens(pieces):
    text = "".join(pieces)
    assert tokenize(text) == _reference_tokenize(text)


@pytest.mark.parametrize("text", [ONE_MB_WORD, MIXED * 10, "a-" * 500_000, "a1" * 500_000],
                         ids=["1MB-word", "1MB-mixed", "hyphens", "letters-digits"])
def test_tokenizing_is_linear(text):
    _, small = timed(tokenize, text[:10_000])
    _, big = timed(tokenize, text[:1_000_000])
    # 100x the text: about 100x the time (a quadratic cost: 10,000x, minutes). Generous: a
    # loaded machine's timings jump; a million one-character tokens take ~1 s
    assert big < 300 * small + 0.5 and big < 10.0


# ------------------------------------------------------------------------ the Python API

@pytest.mark.parametrize("text, says", [
    (ONE_MB_WORD, f"too long: 1,000,000 characters (at most {MAX_CHARS:,})"),
    (MIXED, f"too long: 100,000 characters (at most {MAX_CHARS:,})"),
    (MIXED[:MAX_CHARS], f"(at most {MAX_TOKENS})"),
    ("go " + "a" * (MAX_WORD_CHARS + 1), f"a word of the instruction is too long: "
                                        f"{MAX_WORD_CHARS + 1} characters"),
    ("a" * MAX_CHARS, f"at most {MAX_WORD_CHARS}"),
])
def test_the_api_refuses_overlong_input_at_once_in_one_short_line(nav, text, says):
    with pytest.raises(NavplanError) as e:
        timed(nav.translate, text, FLOOR, "O-0")
    t0 = time.perf_counter()
    with pytest.raises(NavplanError):
        nav.prepare(text, FLOOR, "O-0")
    assert time.perf_counter() - t0 < BUDGET_S
    msg = str(e.value)
    assert says in msg and "\n" not in msg and len(msg) < 300, msg


def test_a_token_in_a_message_is_cut():
    msg = str(NavplanError("start node is not in map", token="x" * 20_000))
    assert len(msg) < 200 and "20,000 characters" in msg


# ------------------------------------------------------------------------ the CLI

def run_cli(args):
    from navplan.apps.cli import main
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        t0 = time.perf_counter()
        rc = main(args)
    return rc, out.getvalue(), err.getvalue(), time.perf_counter() - t0


@pytest.mark.parametrize("text", [ONE_MB_WORD, MIXED], ids=["1MB-word", "100k-mixed"])
def test_the_cli_refuses_overlong_input_before_the_model_loads(text):
    rc, out, err, took = run_cli(["translate", "--map", FLOOR, "--start", "O-0", text])
    assert rc == 2 and out == "" and took < BUDGET_S
    assert err.count("\n") == 1 and "too long" in err and len(err) < 300


def test_the_cli_file_reports_overlong_lines_and_translates_the_others(model, tmp_path):
    f = tmp_path / "long.txt"
    f.write_text(f"O-0\t{ONE_MB_WORD}\nO-0\t{MIXED}\nO-0\tgo out of the office and turn left\n")
    rc, out, err, took = run_cli(["translate", "--model", str(model), "--map", FLOOR,
                                  "--file", str(f), "--json", "--threads", "1"])
    import torch
    torch.set_num_threads(1)
    assert rc == 2 and took < 3 * BUDGET_S     # the model loads here too
    lines = [json.loads(x) for x in out.splitlines()]
    assert [x.get("line") for x in lines] == [1, 2, 3]
    assert "too long" in lines[0]["error"] and "too long" in lines[1]["error"]
    assert "behaviors" in lines[2]
    assert max(len(x) for x in err.splitlines()) < 300


# ------------------------------------------------------------------------ the service

@pytest.mark.parametrize("text", ["a" * 900_000, MIXED, "a" * MAX_CHARS],
                         ids=["900k-word", "100k-mixed", "20k-word"])
def test_the_service_refuses_overlong_input_at_once(nav, text):
    from fastapi.testclient import TestClient
    from navplan.apps.http.serve import create_app
    with TestClient(create_app(nav, {"floor": FLOOR})) as c:
        t0 = time.perf_counter()
        r = c.post("/translate", json={"instruction": text, "map": "floor", "start": "O-0"})
        took = time.perf_counter() - t0
        assert r.status_code == 422 and took < BUDGET_S
        assert len(r.text) < 1000 and "aaaaaaaaaa" * 20 not in r.text
        assert c.get("/healthz").status_code == 200
