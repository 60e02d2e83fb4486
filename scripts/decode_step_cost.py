"""What one request's decode step costs and how many rows it runs: the default answer on the
first floors dev requests (one at a time, one thread, the bundled model), each decoder step's
rows counted, then one such step and its GRU cell timed alone (wall µs, the median of
``--repeat`` calls). Writes results/decode-step-cost.json.

    python scripts/decode_step_cost.py               # 40 floors dev requests
    python scripts/decode_step_cost.py --requests 100 --json /tmp/step.json

Why the figures matter (docs/speed.md, "Why the 10 ms goal is not met"): a step over a few
rows costs mostly the fixed cost of its small operations, so fewer rows stop paying soon.
"""
from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parents[1]


def timed_us(fn, repeat: int) -> float:
    for _ in range(repeat // 10 + 1):       # warm
        fn()
    got = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        got.append(time.perf_counter() - t)
    return statistics.median(got) * 1e6


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--requests", type=int, default=40, help="floors dev requests (in order)")
    ap.add_argument("--repeat", type=int, default=2000, help="calls a timed figure is made of")
    ap.add_argument("--json", default="results/decode-step-cost.json")
    args = ap.parse_args(argv)
    import torch
    from navplan.api import Navigator
    from navplan.decode import ensemble as ens_module
    from navplan.core.files import write_atomic
    from navplan.experiments.floors.devset import load_floors
    from navplan.core.provenance import command_line, git_commit, machine_info, utc_now
    nav = Navigator.load(threads=1)
    items = [(it.instruction, fl.map, it.start) for fl in load_floors(HERE / "data" / "floors")
             for it in fl.items][:args.requests]
    steps = []      # (ensemble, a copy of the step's states) of every decoder step
    real = ens_module.Ensemble.forward_decoder

    def counted(self, states, read=False):
        steps.append((self, [ens_module.MemberState(s.memory, s.x.clone(),
                                                    tuple(t.clone() for t in s.state))
                             for s in states], read))
        return real(self, states, read)

    ens_module.Ensemble.forward_decoder = counted
    try:
        for text, m, start in items:
            nav.run([nav.prepare(text, m, start)])
    finally:
        ens_module.Ensemble.forward_decoder = real
    rows = [st[0].x.shape[0] for _, st, _ in steps]
    # the step of the median row count, timed as the loop calls it, and its GRU cell alone
    typical = sorted(rows)[len(rows) // 2]
    ensemble, states, read = next(s for s in steps if s[1][0].x.shape[0] == typical)
    cell = ensemble.models[0].decoder.cell
    s = states[0]
    cell_input = torch.cat([s.x, s.state[1]], dim=-1)
    with torch.inference_mode():
        step_us = timed_us(lambda: ensemble.forward_decoder(
            [ens_module.MemberState(s.memory, s.x, s.state)], read=read), args.repeat)
        cell_us = timed_us(lambda: torch.gru_cell(cell_input, s.state[0], cell.weight_ih,
                                                  cell.weight_hh, cell.bias_ih, cell.bias_hh),
                           args.repeat)
        one_op_us = timed_us(lambda: torch.tanh(s.state[0]), args.repeat)
    out = {"command": command_line("python scripts/decode_step_cost.py", argv),
           "commit": git_commit(), "date": utc_now(), "machine": machine_info(),
           "requests": len(items), "steps": len(rows),
           "rows_per_step_mean": round(statistics.fmean(rows), 2), "rows_per_step_max": max(rows),
           "rows_of_the_timed_step": typical, "hidden": int(s.state[0].shape[-1]),
           "step_us": round(step_us, 1), "gru_cell_us": round(cell_us, 1),
           "one_elementwise_op_us": round(one_op_us, 1),
           "unit": "wall µs, median of --repeat calls, one thread"}
    write_atomic(args.json, json.dumps(out, indent=2) + "\n")
    print(json.dumps(out, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
