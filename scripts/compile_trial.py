"""A torch.compile trial: does compiling a GRU step's gate arithmetic pay on this CPU?

    python scripts/compile_trial.py [--threads 1] [--repeats 2000]

The recurrences of a training step (model/recurrence.py) spend their time in two places per
time step: one matrix product (the hidden projection) and a handful of elementwise gate
operations on a (rows, 3h) tensor. torch.compile (inductor, C++ through gcc on CPU) can fuse
the elementwise part into one loop; whether that beats eager depends on the call overhead of a
compiled function against the few microseconds each eager operation costs. This times, at the
sizes a training step really has, one GRU step three ways and prints them:

  eager          recurrence.py's functions as they are (the code trains with these)
  compiled       the same gate function under torch.compile(dynamic=True)
  product only   the hidden projection alone: the floor no gate fusion can go below

Timings taken the two ways in turn, so a loaded machine disturbs both alike.
"""
from __future__ import annotations

import argparse
import os
import statistics
import sys
import time

import torch

from navplan.model.recurrence import _gru_gates


def gates_pure(gi, gh, hp):
    """The same arithmetic as _gru_gates without out= buffers (compiles more simply)."""
    hid = hp.shape[-1]
    rz = torch.sigmoid(gi[:, :2 * hid] + gh[:, :2 * hid])
    n = torch.tanh(gi[:, 2 * hid:] + rz[:, :hid] * gh[:, 2 * hid:])
    return torch.lerp(n, hp, rz[:, hid:]), rz, n


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--repeats", type=int, default=2000)
    a = p.parse_args(argv)
    torch.set_num_threads(a.threads)
    hid = 128
    w = torch.randn(3 * hid, hid) * 0.1
    b = torch.zeros(3 * hid)
    try:
        compiled = torch.compile(gates_pure, dynamic=True)
        compiled(torch.randn(8, 3 * hid), torch.randn(8, 3 * hid), torch.randn(8, hid))
    except Exception as e:  # no compiler on the machine: say so, the code does not need it
        print(f"torch.compile unavailable here: {type(e).__name__}: {e}".splitlines()[0])
        return 0
    print(f"torch {torch.__version__}, {a.threads} thread(s), load average "
          f"{os.getloadavg()[0]:.2f} on {os.cpu_count()} cores; one GRU step, hidden {hid}")
    print(f"{'rows':>6} {'eager us':>9} {'compiled us':>12} {'product only us':>16} "
          f"{'compiled/eager':>15}")
    for rows in (16, 64, 256):
        gi, hp = torch.randn(rows, 3 * hid), torch.randn(rows, hid)
        gh, rz, n, h = (torch.empty(rows, 3 * hid), torch.empty(rows, 2 * hid),
                        torch.empty(rows, hid), torch.empty(rows, hid))
        for _ in range(50):  # warm-up, and compile for this size
            compiled(gi, torch.addmm(b, hp, w.t()), hp)

        def eager():
            _gru_gates(gi, torch.addmm(b, hp, w.t(), out=gh), hp, rz, n, h)

        def comp():
            compiled(gi, torch.addmm(b, hp, w.t(), out=gh), hp)

        def product():
            torch.addmm(b, hp, w.t(), out=gh)

        times = {f: [] for f in (eager, comp, product)}
        for _ in range(5):
            for f in times:
                t0 = time.perf_counter()
                for _ in range(a.repeats):
                    f()
                times[f].append((time.perf_counter() - t0) / a.repeats * 1e6)
        e, c, m = (statistics.median(times[f]) for f in (eager, comp, product))
        print(f"{rows:>6} {e:>9.1f} {c:>12.1f} {m:>16.1f} {c / e:>15.2f}")
    # the results agree
    gi, hp = torch.randn(64, 3 * hid), torch.randn(64, hid)
    gh = torch.addmm(b, hp, w.t())
    want = _gru_gates(gi, gh, hp, torch.empty(64, 2 * hid), torch.empty(64, hid),
                      torch.empty(64, hid))
    print("compiled step equals eager:", torch.allclose(compiled(gi, gh, hp)[0], want, atol=1e-6))
    return 0


if __name__ == "__main__":
    sys.exit(main())
