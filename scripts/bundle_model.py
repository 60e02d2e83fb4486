"""Ship a trained checkpoint with the package, with a model card beside it.

    python scripts/bundle_model.py --run runs/fidelity/layout/multihead-s1 --results results/layout-dev-chosen/results.json

Copies the run's best.pt (weights, config, vocabularies, data manifest; no optimizer state) to
src/navplan/bundled/multihead.pt and writes MODEL_CARD.md from the figures that
`navplan reproduce` measured for that run — nothing in the card is typed by hand.
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path

import torch

from navplan.config import DECODERS
from navplan.reproduce import settings_label

ROOT = Path(__file__).resolve().parent.parent
BUNDLED = ROOT / "src" / "navplan" / "bundled"
KEEP = ("format", "weights", "config", "vocabs", "manifest", "epoch", "best", "history")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--run", required=True, help="run directory with best.pt")
    ap.add_argument("--results", default="results/layout/results.json")
    ap.add_argument("--name", default="multihead")
    args = ap.parse_args()
    run = Path(args.run)
    ckpt = torch.load(run / "best.pt", map_location="cpu", weights_only=True)
    small = {k: ckpt[k] for k in KEEP if k in ckpt}
    BUNDLED.mkdir(parents=True, exist_ok=True)
    out = BUNDLED / f"{args.name}.pt"
    torch.save(small, out)
    results = json.loads(Path(args.results).read_text())
    figures = results["figures"][run.name]
    cfg = small["config"]
    rows = []
    for decoder in DECODERS:
        if decoder not in figures:
            continue
        for split, title in (("dev", "dev"), ("test", "Test-Repeated"), ("test_diff_maps", "Test-New")):
            m = figures[decoder].get(split)
            if m:
                rows.append(f"| {decoder} | {title} | {m['F1']:.2f} | {m['M@0']:.2f} | {m['M@1']:.2f} | "
                            f"{m['M@2']:.2f} | {m['ED']:.2f} | {m.get('goal', float('nan')):.2f} |")
    run_info = results["runs"][run.name]
    card = f"""# Model card: bundled `{args.name}.pt`

- **Model**: {cfg['model']} translator (Cerda-Mardini et al. 2020 on Zang et al. 2018):
  GloVe ({cfg['glove']}, 50-d) -> Bi-GRU; triplets -> Bi-GRU; {cfg['heads']}-head attention fusion;
  FC -> context; GRU decoder. Hidden {cfg['hidden']}, dropout {cfg['dropout']}, Adam lr {cfg['lr']},
  clip {cfg['clip']}, batch {cfg['batch_size']}, seed {cfg['seed']}; changed from the Config defaults: {settings_label(cfg) or 'nothing'}.
- **Data**: Zang et al.'s dataset, train split; **{results['graphs']}**. The vocabulary holds
  the words of the training instructions and the node parts of the training graphs (room and
  corridor names, `@<slot>` names of empty corridor slots, the headings N/W/S/E) and the
  behaviors; other words and names map to `<unk>` (`navplan map check --model` lists them).
  It reads maps best whose corridors are rows of positions, as the layout graphs are.
- **Training**: `{results['command']}` at commit `{results['commit']}` ({results['date']}):
  {run_info['epochs_run']} epochs run (limit {run_info['config']['epochs']}, early-stopping
  patience {run_info['config']['patience']}); this checkpoint is epoch {run_info['best_epoch']},
  selected on dev M@0 ({run_info['best_dev_M@0']:.2f}, masked greedy).
- **Size**: {out.stat().st_size / 1e6:.1f} MB.

Measured by that `navplan reproduce` run (F1, M@k, goal in %; ED in behaviors; the graphs named
above; goal: the plan ends at the goal and nowhere else):

| decoder | split | F1 | M@0 | M@1 | M@2 | ED | goal |
|---|---|---|---|---|---|---|---|
""" + "\n".join(rows) + """

Intended use: research comparisons and demos of instruction-to-plan translation on maps drawn
like the dataset's (node names O-, R-, K-, B-, C- with numbers; the 12 behaviors). Plans should
be checked for executability (the masked and beam decoders only emit executable plans) before a
robot runs them.
"""
    (BUNDLED / "MODEL_CARD.md").write_text(card)
    print(f"wrote {out} ({out.stat().st_size / 1e6:.1f} MB) and {BUNDLED / 'MODEL_CARD.md'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
