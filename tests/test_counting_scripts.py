"""The dev-only experiment scripts: the goal pointer (candidate walks, a scorer
that learns) and the counting-word breakdown of the error analysis."""
import importlib.util
import json
from types import SimpleNamespace
from pathlib import Path

import pytest
import torch

from navplan.maps.graph import Map, Triplet

SCRIPTS = Path(__file__).resolve().parent.parent / "scripts"


def script(name):
    spec = importlib.util.spec_from_file_location(name, SCRIPTS / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def corridor_examples():
    """Four instructions on one corridor of four doors on the right and four on the left:
    "the first ... fourth door on the right", each walk one more cf than the last."""
    slots = [f"C-1 s{i}" for i in range(4)]
    triplets = [Triplet("O-9", "ool", slots[0])]
    for i, slot in enumerate(slots):
        triplets += [Triplet(slot, "ior", f"O-{i + 1}"), Triplet(slot, "iol", f"R-{i + 1}")]
        if i + 1 < len(slots):
            triplets.append(Triplet(slot, "cf", slots[i + 1]))
    floor = Map(triplets)
    words = ("first", "second", "third", "fourth")
    return [SimpleNamespace(instruction=f"go out and enter the {w} door on the right",
                            tokens=f"go out and enter the {w} door on the right".split(),
                            graph=floor, start="O-9", behaviors=["ool"] + ["cf"] * i + ["ior"])
            for i, w in enumerate(words)]


def test_the_gold_plan_is_a_candidate_walk_and_the_pointer_overfits_to_it():
    gp = script("goal_pointer")
    examples = corridor_examples()
    words = ["<pad>", "<unk>"] + sorted({w for ex in examples for w in ex.tokens})
    prepared = [gp.Prepared(ex, {w: i for i, w in enumerate(words)}) for ex in examples]
    for p in prepared:
        # every candidate is a walk the map can take from the start, one a room: 8 rooms
        assert len(p.walks) == 8 and p.gold >= 0
        assert all(p.example.graph.walk("O-9", walk).executable for walk in p.walks)
    torch.manual_seed(0)
    model = gp.GoalPointer(torch.randn(len(words), 8), hidden=16, dropout=0.0)
    before = gp.exact_match(model, prepared)
    optimizer = torch.optim.Adam(model.parameters(), lr=3e-3)
    for _ in range(150):
        model.train()
        loss = torch.stack([torch.nn.functional.cross_entropy(s[None], torch.tensor([p.gold]))
                            for p, s in zip(prepared, model(prepared))]).mean()
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
    # the four instructions differ in one word only: the ordinal picks the door
    assert gp.exact_match(model, prepared) == 100.0 > before


def test_training_keeps_the_gold_walk_and_its_nearest_rivals():
    gp = script("goal_pointer")
    assert gp.edit_distance(["ool", "cf", "ior"], ["ool", "cf", "cf", "ior"]) == 1
    assert gp.edit_distance([], ["cf", "cf"]) == 2


def test_exact_match_by_counting_words():
    ea = script("error_analysis")
    instructions = ["enter the second door", "pass two doors and enter", "go to the next door"]
    gold = ["O-1 ool C-1 cf C-1 ior O-2", "O-1 ool C-1 cf C-1 cf C-1 ior O-3", "O-1 oor C-1 iol O-4"]
    pred = ["ool cf ior", "ool cf ior", "oor iol"]
    rows = ea.by_words(instructions, gold, pred)
    assert rows["ordinal (first, 2nd, ...)"] == {"instructions": 1, "share": 100 / 3, "exact": 100.0}
    assert rows["cardinal count (pass two doors)"]["exact"] == 0.0
    assert rows["next"]["instructions"] == 1 and rows["last / final"]["instructions"] == 0
    named = ea.by_words(["office 10 is on the right", "leave Room #3", "the kitchen"],
                        gold, pred)["a room's name (office 10, room #3, the kitchen)"]
    assert named["instructions"] == 3


def test_a_cf_only_error_is_right_once_every_cf_is_removed():
    """One definition, as the docs state it: a run that goes from one cf to none counts too."""
    ea = script("error_analysis")
    assert ea.cf_only_error(["ool", "cf", "lt", "ior"], ["ool", "lt", "cf", "cf", "ior"])
    assert not ea.cf_only_error(["ool", "cf", "ior"], ["ool", "cf", "ior"])      # right
    assert not ea.cf_only_error(["ool", "cf", "ior"], ["oor", "cf", "ior"])
    r = ea.analyse(["O-1 ool C-1 cf C-1 ior O-2", "O-1 ool C-1 ior O-3"], ["ool ior", "ool ior"])
    assert r["errors"] == 1 and r["errors_only_cf_counts"] == 1 and r["right_without_cf"] == 100


def test_paired_test_from_prediction_files(tmp_path, capsys):
    pt = script("paired_test")
    gold = tmp_path / "gold.answer"
    gold.write_text("".join(f"O-1 ool C-1 {'cf C-1 ' * (i % 3)}ior O-{i}\n" for i in range(40)))
    right = tmp_path / "right.txt"
    right.write_text("".join(f"ool {'cf ' * (i % 3)}ior\n" for i in range(40)))
    wrong = tmp_path / "wrong.txt"
    wrong.write_text("".join(f"ool {'cf ' * (i % 3 if i % 2 else 3)}ior\n" for i in range(40)))
    assert pt.main(["--gold", str(gold), "--better", str(right), "--worse", str(wrong),
                    "--json"]) == 0
    test = json.loads(capsys.readouterr().out)
    # the worse system walks three cf on the 20 even lines, which no gold plan does: it misses
    # exactly those, a gap of 50 points and well beyond noise
    assert test["gap"] == 50.0 and test["p"] < 0.01 and test["worse_M@0_per_seed"] == [50.0]
    short = tmp_path / "short.txt"
    short.write_text("ool ior\n")
    assert pt.main(["--gold", str(gold), "--better", str(short), "--worse", str(wrong)]) == 2
    assert "short.txt" in capsys.readouterr().err


def test_the_pointer_decodes_every_example_even_one_with_no_candidate_walk():
    gp = script("goal_pointer")
    examples = corridor_examples()
    stranded = SimpleNamespace(**{**examples[0].__dict__, "start": "X-9"})   # not on the map
    words = ["<pad>", "<unk>"] + sorted({w for ex in examples for w in ex.tokens})
    index = {w: i for i, w in enumerate(words)}
    data = [gp.Prepared(ex, index) for ex in [examples[1], stranded, examples[2]]]
    torch.manual_seed(0)
    model = gp.GoalPointer(torch.randn(len(words), 8), hidden=16, dropout=0.0)
    plans = gp.best_walks(model, data)
    assert plans[1] == [] and plans[0] in data[0].walks and plans[2] in data[2].walks


def test_merge_seeds_joins_two_runs_of_one_setting_and_refuses_two_settings(tmp_path):
    merge = script("merge_seeds")

    def run(seed, m0, lr=0.001):
        fig = {"F1": 90.0, "M@0": m0, "M@1": m0 + 5, "M@2": m0 + 8, "ED": 0.5, "goal": m0}
        return {"command": f"navplan reproduce --seeds {seed}", "commit": "abc", "date": "d",
                "graphs": "LAYOUT", "graph_tag": "layout", "data_manifest": {}, "beam_grid": [],
                "compare": [], "config": {"model": "baseline", "lr": lr, "seed": seed},
                "seeds": [seed], "runs": {f"baseline-s{seed}": {"best_epoch": 6}},
                "figures": {f"baseline-s{seed}": {"masked": {s: fig for s in
                                                             ("dev", "test", "test_diff_maps")}}},
                "summary": {"baseline": {"masked": {}}}}

    both = merge.merged(run(1, 70.0), run(3, 74.0))
    assert both["seeds"] == [1, 3] and set(both["runs"]) == {"baseline-s1", "baseline-s3"}
    cell = both["summary"]["baseline"]["masked"]["test"]
    assert cell["M@0"][0] == 72.0 and cell["seeds"] == 2
    assert [m["command"] for m in both["merged_from"]] == ["navplan reproduce --seeds 1",
                                                          "navplan reproduce --seeds 3"]
    with pytest.raises(ValueError, match="configs differ in lr"):
        merge.merged(run(1, 70.0), run(3, 74.0, lr=0.01))
    with pytest.raises(ValueError, match=r"seed\(s\) \[1\] are in both"):
        merge.merged(run(1, 70.0), run(1, 74.0))
