"""`navplan reproduce`: Table 1 of Cerda-Mardini et al. (2020) in one command.

Trains the baseline (Zang et al.) and the multi-head model with the same seeds and data (runs
resume, so an interrupted reproduction picks up where it stopped), evaluates every decoder on
Test-Repeated and Test-New, and writes into ``results/``:

- ``table.md``: the paper's layout, published rows beside ours, with the rebuilt-graph label;
- ``results.json``: every figure, the config, commit, date, command, wall time, epochs run;
- ``predictions/<run>-<decoder>-<split>.txt``: the plans behind every figure (behaviors, one a
  line, aligned with the split's .answer file: ``navplan evaluate --gold ... --pred ...``
  recomputes F1/M@k/ED);
- ``curves.png`` (training loss and dev M@0 per epoch) and ``bars.png`` (M@0/M@1/M@2).

Beam settings are tuned on dev only; the test splits are only ever evaluated. Evaluations are
cached under ``<runs>/eval-cache`` (navplan.experiments.evaluate.EvaluationCache: keyed by commit,
checkpoint and examples; clean trees only), so a reproduction run again, or split over
processes with ``--models``, decodes nothing twice. This module runs the reproduction and
computes its figures; navplan.experiments.report renders them (table.md and the plots) and navplan.core.provenance
says what made them.
"""
from __future__ import annotations

import json
import statistics
import time
from dataclasses import dataclass, field
from pathlib import Path

from .analysis import attention_statistics, plot_attention_classes, render_attention
from .evaluate import EvaluationCache, write_predictions
from .metrics import paired_gap
from .report import (COLUMNS, ENSEMBLE_DECODERS, TEST_SPLITS, heads_of, plot_bars, plot_curves,
                     render_table)
from .train import log, train
from ..core.config import BEAM, DECODERS, MODELS, Config
from ..core.errors import NavplanError
from ..core.files import write_atomic
from ..core.provenance import git_commit, recorded_manifest, torch_info, utc_now
from ..data.dataset import SPLIT_TITLES, dataset_for
from ..decode import DecodeSpec, Ensemble
from ..translate.checkpoint import load_checkpoint, read_checkpoint

# Width and length normalisation only, never require_room (why: results/NOTES.md).
BEAM_GRID = [DecodeSpec("beam", beam=b, alpha=a) for b in (3, 5) for a in (0.0, 1.0)]


def tune_beam(evaluate, dev, log_prefix=""):
    """Pick the beam settings with the best dev M@0 (ties: smaller beam, first in the grid).
    ``evaluate(examples, spec)`` returns (metrics, plans)."""
    best, best_m0 = None, -1.0
    for spec in BEAM_GRID:
        m0 = evaluate(dev, spec)[0]["M@0"]
        log(f"{log_prefix}beam {spec.settings()}: dev M@0 {m0:.2f}")
        if m0 > best_m0:
            best, best_m0 = spec, m0
    return best, best_m0


@dataclass(frozen=True)
class Reproduction:
    """What a reproduction trains, evaluates and writes (`navplan reproduce`'s arguments)."""
    config: Config = field(default_factory=Config)   # each run's, less its model, seed, epochs
    models: tuple[str, ...] = MODELS
    seeds: tuple[int, ...] = (1,)
    decoders: tuple[str, ...] = DECODERS
    ensemble: bool = True            # also each model's ensemble of its seeds (several seeds)
    data: str | Path | None = None   # the dataset directory (navplan.data.dataset.find_data_dir)
    out: str | Path | None = None    # results directory; None: results/<graph tag>
    runs: str | Path = "runs/reproduce"   # run directories, under <runs>/<graph tag>
    train_limit: int | None = None   # the first N examples of each split (None: all)
    dev_limit: int | None = None
    test_limit: int | None = None
    command: str = ""                # the command line, recorded in results.json
    # earlier results.json files whose rows the table shows beside ours (labelled with their
    # graphs)
    compare: tuple = ()
    # also evaluate every seed on the all-plans variant of the same graphs (prediction files
    # named ``...-all-plans-``)
    all_plans_too: bool = False
    # a model's own epoch budget where it differs from the config's (e.g. the baseline keeps a
    # shorter schedule when time is short)
    epochs_of: dict[str, int] = field(default_factory=dict)


def run_reproduction(repro: Reproduction) -> dict:
    """Train every model and seed of ``repro``, evaluate every decoder on dev and both test
    sets, write the table, results.json, predictions and plots; return the results."""
    data, base_config = repro.data, repro.config
    models, seeds, decoders = repro.models, repro.seeds, repro.decoders
    dev_limit, test_limit = repro.dev_limit, repro.test_limit
    t_start = time.time()
    dataset = dataset_for(base_config, data)
    tag = dataset.graph_tag          # in every run directory and prediction file name
    out = Path(repro.out if repro.out is not None else Path("results") / tag)
    runs = Path(repro.runs) / tag
    (out / "predictions").mkdir(parents=True, exist_ok=True)
    dev = dataset.examples["dev"][:dev_limit]
    tests = {s: dataset.examples[s][:test_limit] for s in TEST_SPLITS}
    results = {"command": repro.command, "date": utc_now(), "commit": git_commit(),
               "graphs": dataset.graph_label, "graph_tag": tag, "data_manifest": recorded_manifest(dataset.manifest),
               "config": base_config.to_dict(), "seeds": list(seeds),
               "beam_grid": [spec.settings() for spec in BEAM_GRID],
               "runs": {}, "figures": {}, **torch_info()}
    cache = EvaluationCache(runs / "eval-cache", results["commit"])
    results["epochs_of"] = {m: repro.epochs_of.get(m, base_config.epochs) for m in models}
    trained = train_runs(dataset, models, seeds, base_config, runs, results["runs"],
                         epochs_of=results["epochs_of"], train_limit=repro.train_limit,
                         dev_limit=dev_limit)
    exact: dict = {}  # system -> decoder -> split -> per-example exact match, for the paired test
    for sys_name, model, checkpoints in systems_of(trained, repro.ensemble):
        def evaluate(examples, spec):
            return cache.evaluate(model, checkpoints, examples, dataset.maps, spec)
        for decoder in decoders:
            spec = system_spec(model, decoder, evaluate, dev, results["figures"], sys_name)
            if spec is None:
                continue
            for split, examples in {"dev": dev, **tests}.items():
                metrics, plans = evaluate(examples, spec)
                results["figures"].setdefault(sys_name, {}).setdefault(decoder, {})[split] = metrics
                exact.setdefault(sys_name, {}).setdefault(decoder, {})[split] = [
                    float(list(p.behaviors) == list(ex.behaviors)) for p, ex in zip(plans, examples)]
                write_predictions(out / "predictions" / f"{tag}-{sys_name}-{decoder}-{split}.txt",
                                  plans)
                log(f"{sys_name} {decoder} {split}: M@0 {metrics['M@0']:.2f}")
    if repro.all_plans_too and dataset.manifest.get("protocol") == "leak-free":
        results["all_plans"] = evaluate_all_plans(data, base_config, trained, decoders, results,
                                                  out, test_limit, cache)
    results["compare"] = [load_comparison(p) for p in repro.compare]
    results["summary"] = summarize(results, models, seeds, decoders)
    if {"baseline", "multihead"} <= set(trained):
        results["significance"] = compare_models(exact, results, seeds, decoders)
    if "multihead" in trained:
        results["attention"] = write_attention_analysis(trained["multihead"][0][:2], dataset, tests, out,
                                                        results["graphs"])
    results["wall_seconds"] = round(time.time() - t_start, 1)
    write_outputs(results, out, models, seeds, decoders)
    return results


def train_runs(dataset, models, seeds, base_config: Config, runs: Path, run_info: dict,
               epochs_of: dict[str, int] | None = None, **limits) -> dict[str, list]:
    """Train (or resume) every model and seed, each model for its ``epochs_of`` (default the
    config's epochs); ``run_info`` gets each run's epochs, best epoch, history and config.
    Returns {model: [(seed, best model, best.pt path)]}."""
    trained: dict[str, list] = {}
    for model_name in models:
        for seed in seeds:
            name = f"{model_name}-s{seed}"
            cfg = base_config.replace(model=model_name, seed=seed,
                                      epochs=(epochs_of or {}).get(model_name, base_config.epochs))
            log(f"== {name}: training (resumes if {runs / name} has a checkpoint)")
            best_path = train(dataset, cfg, runs / name, resume=True, **limits)
            model, ckpt = load_checkpoint(best_path)
            last = read_checkpoint(runs / name / "last.pt")
            run_info[name] = {"epochs_run": len(last["history"]), "best_epoch": ckpt["epoch"],
                              "best_dev_M@0": ckpt["best"], "history": last["history"],
                              "config": ckpt["config"], "checkpoint": str(best_path)}
            trained.setdefault(model_name, []).append((seed, model, best_path))
    return trained


def systems_of(trained: dict[str, list], ensemble: bool) -> list[tuple]:
    """What is evaluated: (name, model or Ensemble, checkpoint paths) for every seed and, with
    ``ensemble`` and several seeds, each model's ensemble of its seeds."""
    systems = []
    for model_name, members in trained.items():
        systems += [(f"{model_name}-s{seed}", m, [path]) for seed, m, path in members]
        if ensemble and len(members) > 1:
            systems.append((f"{model_name}-ensemble", Ensemble([m for _, m, _ in members]),
                            [path for _, _, path in members]))
    return systems


def system_spec(model, decoder: str, evaluate, dev, figures: dict, sys_name: str
                ) -> DecodeSpec | None:
    """The spec a system's ``decoder`` row is decoded with: beam settings tuned on dev (and
    recorded in ``figures[sys_name]``), or None where the system has no such row (an
    ensemble's outside ENSEMBLE_DECODERS)."""
    if decoder == BEAM:
        spec, dev_m0 = tune_beam(evaluate, dev, f"{sys_name} ")
        figures.setdefault(sys_name, {}).setdefault("beam_settings",
                                                    {**spec.settings(), "dev_M@0": dev_m0})
        return spec
    if isinstance(model, Ensemble) and decoder not in ENSEMBLE_DECODERS:
        return None
    return DecodeSpec(decoder)


def write_outputs(results: dict, out: Path, models, seeds, decoders) -> None:
    """results.json, and what navplan.experiments.report makes of it: table.md, curves.png, bars.png."""
    write_atomic(out / "results.json", json.dumps(results, indent=2) + "\n")
    write_atomic(out / "table.md", render_table(results, models, seeds, decoders))
    plot_curves(results, out / "curves.png")
    plot_bars(results, out / "bars.png")
    log(f"wrote {out}/table.md, results.json, predictions/, curves.png, bars.png")


def evaluate_all_plans(data, base_config, trained, decoders, results, out: Path, test_limit,
                       cache: EvaluationCache):
    """The same checkpoints on the all-plans variant of their graphs (each test example's own
    plan helps build its graph): how much leave-one-out costs. Beam settings are the ones dev
    chose under the leak-free protocol; seeds only, no ensembles."""
    dataset = dataset_for(base_config, data, protocol="all-plans", force=True)
    tag = dataset.graph_tag
    figures: dict = {"graphs": dataset.graph_label, "tag": tag}
    for model_name, members in trained.items():
        for seed, model, path in members:
            name = f"{model_name}-s{seed}"
            for decoder in decoders:
                spec = DecodeSpec(decoder)
                if decoder == BEAM:
                    s = results["figures"][name]["beam_settings"]
                    spec = DecodeSpec.of(spec, **{k: s[k] for k in spec.settings()})
                for split in TEST_SPLITS:
                    examples = dataset.examples[split][:test_limit]
                    metrics, plans = cache.evaluate(model, [path], examples, dataset.maps, spec)
                    figures.setdefault(name, {}).setdefault(decoder, {})[split] = metrics
                    write_predictions(out / "predictions" / f"{tag}-{name}-{decoder}-{split}.txt",
                                      plans)
                    log(f"{name} {decoder} {split} ({tag}): M@0 {metrics['M@0']:.2f}")
    return figures


def load_comparison(path) -> dict:
    """The rows of an earlier reproduction, to show beside this one's."""
    try:
        r = json.loads(Path(path).read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise NavplanError("--compare: file not found", file=str(path)) from None
    except (OSError, UnicodeDecodeError) as e:
        raise NavplanError(f"--compare: cannot read it ({getattr(e, 'strerror', None) or e})",
                           file=str(path)) from None
    except (json.JSONDecodeError, RecursionError) as e:
        raise NavplanError(f"--compare: not a results.json ({e})", file=str(path)) from None
    if not isinstance(r, dict) or "graphs" not in r:
        raise NavplanError("--compare: not a results.json of `navplan reproduce` (no 'graphs')",
                           file=str(path))
    return {"file": str(path), "graphs": r["graphs"], "command": r.get("command", ""),
            "commit": r.get("commit", ""), "seeds": r.get("seeds", []),
            "summary": r.get("summary", {}), "heads": heads_of(r), "config": r.get("config", {})}


def write_attention_analysis(seed_model, dataset, tests, out: Path, graphs: str) -> dict:
    """Per-head statistics of the first multi-head seed on both test sets -> attention.md, PNGs."""
    seed, model = seed_model
    parts, stats_all = [f"# Attention analysis: multi-head model, seed {seed} ({graphs})", ""], {}
    for split, examples in tests.items():
        stats = attention_statistics(model, examples, dataset.maps)
        stats_all[split] = stats
        title = f"{SPLIT_TITLES[split]}, multihead-s{seed}"
        parts.append(render_attention(stats, title))
        png = f"attention-classes-{split}.png"
        plot_attention_classes(stats, out / png, f"attention mass by word class, {title}")
        parts += [f"![attention mass by word class]({png})", ""]
    write_atomic(out / "attention.md", "\n".join(parts) + "\n")
    return stats_all


def summarize(results, models, seeds, decoders):
    """Mean and std over seeds of every figure: {model: {decoder: {split: {col: [mean, std]}}}}."""
    summary = {}
    for model_name in models:
        for decoder in decoders:
            for split in ("dev", *TEST_SPLITS):
                per_seed = [results["figures"].get(f"{model_name}-s{s}", {}).get(decoder, {}).get(split)
                            for s in seeds]
                per_seed = [m for m in per_seed if m]
                if not per_seed:
                    continue
                cell = {}
                for col in COLUMNS + ["goal"]:
                    vals = [m[col] for m in per_seed if col in m]
                    if vals:
                        cell[col] = [statistics.fmean(vals),
                                     statistics.stdev(vals) if len(vals) > 1 else 0.0]
                cell["seeds"] = len(per_seed)
                summary.setdefault(model_name, {}).setdefault(decoder, {})[split] = cell
    return summary


def compare_models(exact, results, seeds, decoders, better="multihead", worse="baseline"):
    """M@0 of the multi-head model minus the baseline's, per decoder and test split: the paired
    test over examples (seed means) and the per-seed ranges, so a gap can be told from noise."""
    out = {}
    for decoder in decoders:
        for split in TEST_SPLITS:
            runs = {m: [exact.get(f"{m}-s{s}", {}).get(decoder, {}).get(split) for s in seeds]
                    for m in (better, worse)}
            if not all(r is not None for rs in runs.values() for r in rs):
                continue
            test = paired_gap(runs[better], runs[worse])
            for m in (better, worse):
                per_seed = [results["figures"][f"{m}-s{s}"][decoder][split]["M@0"] for s in seeds]
                test[f"{m}_M@0_per_seed"] = per_seed
            test["every_seed_above"] = (min(test[f"{better}_M@0_per_seed"])
                                        > max(test[f"{worse}_M@0_per_seed"]))
            out.setdefault(decoder, {})[split] = test
    return out
