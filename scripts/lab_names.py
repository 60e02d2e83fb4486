"""What a lab costs: the model's vocabulary has no lab id (the dataset has no labs), so a lab
was read as <unk>; maps.graph.BORROWED_PREFIX reads it as a free room (R-) id instead.

On the dev examples whose goal is a room R-k, with the goal (or, with ``all``, every R- room of
the map) renamed L-k and the words naming it "lab k": M@0 with the original ids, with the labs
as <unk>, and with the labs read as borrowed R- ids (the bundled model).

    python scripts/lab_names.py [DECODER [LIMIT [all]]]      # default: masked, every example

Writes results/lab-names-DECODER.json (the figures, the command, commit and date).

Measured with the bundled model (every R- room a lab, 265 examples; `python scripts/lab_names.py
routes 100000 all`, results/lab-names-routes.json): routes (the default decoder) M@0 86.04
original / 84.91 <unk> / 86.04 borrowed.
"""
import dataclasses
import json
import sys
import time

import torch
from navplan.api import default_model_path
from navplan.core.domain import KIND_WORDS
from navplan.core.files import write_atomic
from navplan.core.provenance import command_line, git_commit, utc_now
from navplan.data.dataset import dataset_for, example_graph
from navplan.data.names import renamed_example, name_index
from navplan.experiments.evaluate import evaluate_examples
from navplan.translate.checkpoint import load_checkpoint
import navplan.maps.graph as G
torch.set_num_threads(1)
dec = sys.argv[1] if len(sys.argv) > 1 else "masked"
limit = int(sys.argv[2]) if len(sys.argv) > 2 else 10**9
ALL = len(sys.argv) > 3 and sys.argv[3] == "all"
model, ckpt = load_checkpoint(default_model_path())
ds = dataset_for(model.config)    # $NAVPLAN_DATA, then ../shared/zang2018
dev = ds.examples["dev"]
orig, labbed = [], []
for ex in dev:
    goal = ex.goal
    if not goal.startswith("R-"):
        continue
    g = example_graph(ex, ds.maps)
    rs = sorted({p for n in g.nodes for p in n.split() if p.startswith("R-")}) if ALL else [goal]
    table = {r: "L-" + r[2:] for r in rs}
    new = renamed_example(ex, g, table, words=False)
    toks = list(new.tokens)
    # the words naming a renamed room: its kind word becomes 'lab'
    for m in name_index(g).mentions(ex.tokens):
        if len(m.nodes) == 1 and set(m.nodes) <= set(rs) and KIND_WORDS.get(toks[m.start]) is not None:
            toks[m.start] = "lab"
    new = dataclasses.replace(new, tokens=toks, instruction=" ".join(toks))
    orig.append(ex); labbed.append(new)
    if len(orig) >= limit:
        break
print(f"{len(orig)} dev examples with an R- goal; decoder {dec}; renamed: {'every R- room' if ALL else 'the goal'}", flush=True)
rows = {}
for name, exs, borrow in (("original R-k", orig, True), ("lab L-k, <unk>", labbed, False),
                          ("lab L-k, borrowed R id", labbed, True)):
    G.BORROWED_PREFIX.clear()
    if borrow:
        G.BORROWED_PREFIX["L"] = "R"
    t = time.time()
    met, _ = evaluate_examples(model, exs, ds.maps, dec)
    rows[name] = met
    print(f"{name:>24}: M@0 {met['M@0']:6.2f} goal {met.get('goal',0):6.2f} ED {met['ED']:.2f} ({time.time()-t:.0f}s)", flush=True)
G.BORROWED_PREFIX["L"] = "R"
write_atomic(f"results/lab-names-{dec}.json", json.dumps({
    "command": command_line("python scripts/lab_names.py"), "commit": git_commit(),
    "date": utc_now(), "model": "src/navplan/bundled/multihead.pt",
    "graphs": "layout rebuilt, leak-free (the model's own); dev split",
    "examples": len(orig), "renamed": "every R- room" if ALL else "the goal",
    "figures": rows}, indent=1) + "\n")
