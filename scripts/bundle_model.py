"""Ship a trained checkpoint with the package, with a model card beside it.

    python scripts/bundle_model.py --run runs/fidelity/layout/multihead-s1 \
        --results results/layout-dev-chosen/results.json \
        --trained-by "scripts/train_fidelity.sh layout" --trained-at e5e3b26

Copies the run's best.pt (weights, config, vocabularies, data manifest; no optimizer state) to
src/navplan/bundled/multihead.pt, adds the beam settings that `navplan reproduce` chose on dev
for that run (``decoding``: every interface decodes beam search with them by default, so a user
gets the card's beam rows), and writes MODEL_CARD.md from the figures that reproduction
measured. ``--checkpoint FILE --run-name NAME`` re-bundles a checkpoint already bundled (the
same weights; the settings and the card made again).

What trained the checkpoint: a checkpoint that records it (``trained_by``) says so itself;
one that does not (every checkpoint this project has shipped so far) needs ``--trained-by`` and
``--trained-at``, and the card says they were stated at bundling, beside what the records show.
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path

import torch

from navplan.core.config import DECODERS
from navplan.core.files import write_atomic
from navplan.experiments.report import settings_label

ROOT = Path(__file__).resolve().parent.parent
BUNDLED = ROOT / "src" / "navplan" / "bundled"
KEEP = ("format", "weights", "config", "vocabs", "manifest", "epoch", "best", "history",
        "trained_by")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    source = ap.add_mutually_exclusive_group(required=True)
    source.add_argument("--run", help="run directory with best.pt (its name names the run in "
                                      "results.json)")
    source.add_argument("--checkpoint", help="a checkpoint file to bundle (with --run-name)")
    ap.add_argument("--run-name", help="the run's name in results.json, e.g. multihead-s1")
    ap.add_argument("--results", default="results/layout/results.json")
    ap.add_argument("--name", default="multihead")
    ap.add_argument("--trained-by", help="the command that trained it, where the checkpoint "
                                         "does not record it")
    ap.add_argument("--trained-at", help="the commit it was trained at, likewise")
    args = ap.parse_args()
    path = Path(args.checkpoint) if args.checkpoint else Path(args.run) / "best.pt"
    run_name = args.run_name or (Path(args.run).name if args.run else None)
    if not run_name:
        ap.error("--checkpoint needs --run-name (the run's name in results.json)")
    ckpt = torch.load(path, map_location="cpu", weights_only=True)
    small = {k: ckpt[k] for k in KEEP if k in ckpt}
    if "trained_by" not in small and not (args.trained_by and args.trained_at):
        ap.error(f"{path} does not record what trained it: give --trained-by and --trained-at")
    results = json.loads(Path(args.results).read_text())
    figures = results["figures"][run_name]
    chosen = figures["beam_settings"]
    # the settings its beam rows were decoded with (navplan.translate.checkpoint.decode_settings reads them)
    small["decoding"] = {k: chosen[k] for k in ("beam", "alpha", "require_room")}
    small["decoding_source"] = (f"{args.results}: figures.{run_name}.beam_settings, chosen on "
                                f"dev M@0 ({chosen['dev_M@0']:.2f}) by `navplan reproduce` at "
                                f"{results['commit'][:7]}")
    BUNDLED.mkdir(parents=True, exist_ok=True)
    out = BUNDLED / f"{args.name}.pt"
    tmp = out.with_name(out.name + ".tmp")   # --checkpoint may name the bundled file itself
    torch.save(small, tmp)
    tmp.replace(out)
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
    run_info = results["runs"][run_name]
    training = training_lines(small, results, run_info, args.trained_by, args.trained_at)
    beam = small["decoding"]
    names_line = (
        "It reads the names an instruction gives (`names`: each word and triplet marked with "
        "the place it names, navplan.data.names), and a map's ids it never saw stand in for "
        "known ids of their kind, so `O-107` is read like any office (`navplan map check "
        "--model` warns only where a map has more places of a kind than it knows)."
        if cfg.get("names") else
        "Other node names map to `<unk>` too (`navplan map check --model` lists them).")
    card = f"""# Model card: bundled `{args.name}.pt`

- **Model**: {cfg['model']} translator (Cerda-Mardini et al. 2020 on Zang et al. 2018):
  GloVe ({cfg['glove']}, 50-d) -> Bi-GRU; triplets -> Bi-GRU; {cfg['heads']}-head attention fusion;
  FC -> context; GRU decoder. Hidden {cfg['hidden']}, dropout {cfg['dropout']}, Adam lr {cfg['lr']},
  clip {cfg['clip']}, batch {cfg['batch_size']}, seed {cfg['seed']}; changed from the Config defaults: {settings_label(cfg) or 'nothing'}.
- **Data**: Zang et al.'s dataset, train split; **{results['graphs']}**. The vocabulary holds
  the words of the training instructions and the node parts of the training graphs (room and
  corridor names, `@<slot>` names of empty corridor slots, the headings N/W/S/E) and the
  behaviors; other words map to `<unk>`. {names_line}
  It reads maps best whose corridors are rows of positions, as the layout graphs are.
{training}
- **Evaluated** by `{results['command']}` at commit `{results['commit'][:7]}`
  ({results['date']}), which also chose the beam settings on dev: width {beam['beam']}, alpha
  {beam['alpha']}, end in a room {beam['require_room']}. They are stored in the checkpoint
  (`decoding`) and are the beam defaults of `navplan translate`, `evaluate`, the HTTP service,
  the page and the ROS node, so `--decoder beam` gives the beam rows below.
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

The default answer (`--decoder routes`) is not this model alone: the model's candidates and a
route search over the map's walks, chosen by a reranker fitted on dev for this checkpoint
(`rerank.json` beside it, with its command, commit and cross-validated figures;
`scripts/fit_rerank.py`). Its figures, on the same graphs and on the floors dev set, are in
`results/routes/table.md` (`python scripts/evaluate_routes.py`); a new checkpoint needs its own
weights ([docs/routes.md](../../../docs/routes.md#refitting-the-reranker)).
"""
    write_atomic(BUNDLED / "MODEL_CARD.md", card)
    print(f"wrote {out} ({out.stat().st_size / 1e6:.1f} MB) and {BUNDLED / 'MODEL_CARD.md'}")
    return 0


def training_lines(ckpt: dict, results: dict, run_info: dict, trained_by, trained_at) -> str:
    """The card's Training item: what the checkpoint records about what trained it, else the
    command and commit stated at bundling beside what the records show about them."""
    cfg = ckpt["config"]
    history = run_info.get("history") or ckpt["history"]   # the whole run, not up to its best
    epochs = (f"{run_info['epochs_run']} epochs run (limit {cfg['epochs']}, early-stopping "
              f"patience {cfg['patience']}, {sum(h['epoch_seconds'] for h in history) / 60:.0f} "
              f"min of epochs by its history); this checkpoint is epoch {ckpt['epoch']}, selected "
              f"on dev M@0 ({ckpt['best']:.2f}, decoder {cfg['eval_decoder']})")
    if "trained_by" in ckpt:
        def start(t):   # a fine-tuning run names the checkpoint it started from
            init = t.get("init_from")
            return (f", starting from `{init['path']}` (its epoch {init['epoch']}, SHA-256 "
                    f"`{init['sha256'][:12]}…`)" if init else "")
        segments = "; then ".join(f"`{t['command']}` at commit `{t['commit'][:7]}` ({t['date']}, "
                                  f"from epoch {t['first_epoch']}{start(t)})"
                                  for t in ckpt["trained_by"])
        return f"- **Training**, as the checkpoint records it: {segments}: {epochs}."
    return (f"- **Training**: `{trained_by}` at commit `{trained_at}` (stated at bundling: the "
            f"checkpoint predates the record of what trained it): {epochs}. What the records "
            f"show: the checkpoint's config has threads {cfg['threads']} and the evaluating "
            f"reproduction ran with threads {results['config']['threads']}, taking "
            f"{results['wall_seconds'] / 60:.0f} min in all, so it found the run complete and "
            f"trained none of it.")


if __name__ == "__main__":
    raise SystemExit(main())
