"""`navplan calibrate --model CKPT --out CKPT2`: fit what ``confidence`` means on dev and store
it in a checkpoint (navplan.translate.calibration), with its reliability on dev and the test splits.

The dev split is translated through the same Navigator every interface calls; the method
(temperature, or temperature then isotonic) is the one with the lower 5-fold cross-validated
expected calibration error on dev, the clarify margin the one with the best F1 on dev. The test
splits are only measured, never fitted on. ``--report PREFIX`` writes PREFIX.json and PREFIX.md
(the command, commit, date, the tables), ``--picture FILE`` the reliability diagrams.
"""
from __future__ import annotations

import datetime
import json
import shlex
import sys
from pathlib import Path

from .common import add_data_arg, add_device_arg, threads_int, writable_file
from ...core.config import DECODERS, DEFAULT_DECODER, MASKED
from ...core.errors import NavplanError
from ...core.files import write_all_atomic

TEST_SPLITS = {"test": "Test-Repeated", "test_diff_maps": "Test-New"}


def register(sub) -> None:
    p = sub.add_parser("calibrate", help="fit the confidence on dev and store it in a checkpoint",
                       description=__doc__)
    p.add_argument("--model", metavar="CKPT", help="checkpoint (default: the bundled model)")
    p.add_argument("--out", metavar="CKPT2", required=True,
                   help="the calibrated checkpoint to write (the same path as --model needs "
                        "--force)")
    add_data_arg(p)
    p.add_argument("--decoder", choices=DECODERS, default=MASKED,
                   help=f"the decoder whose plans are calibrated (default: {MASKED}: the "
                        f"default {DEFAULT_DECODER} decoder's answers carry its reranker's own "
                        "dev-fitted probability, and fall back to the model's where a map has "
                        "no corridor positions)")
    p.add_argument("--report", metavar="PREFIX",
                   help="write PREFIX.json and PREFIX.md: figures on dev and test")
    p.add_argument("--picture", metavar="PNG", help="write the reliability diagrams")
    p.add_argument("--force", action="store_true", help="overwrite CKPT2 if it exists")
    p.add_argument("--threads", type=threads_int, default=1, help="torch threads (default 1)")
    add_device_arg(p)
    p.set_defaults(func=run)


def run(args) -> int:
    # the model's code (torch: seconds) only once the arguments are read
    from ...api import Navigator, default_model_path
    from ...translate.calibration import CANDIDATES, Calibration, fit, figures, picture
    from ...translate.checkpoint import read_checkpoint, save_atomic
    from ...data.dataset import dataset_for
    from ...core.provenance import git_commit

    model = Path(args.model) if args.model else default_model_path()
    out = Path(args.out)
    if out.exists() and not args.force:
        raise NavplanError("the output checkpoint exists: give --force to overwrite it",
                           file=str(out))
    writable_file(out, "--out")           # every output before minutes of decoding
    report = Path(args.report) if args.report else None
    if report is not None:
        for suffix in (".json", ".md"):
            writable_file(report.with_name(report.name + suffix), "--report")
    if args.picture:
        writable_file(args.picture, "--picture")

    commit = git_commit()       # now: the checkpoint written below may be a tracked file
    nav = Navigator.load(model, threads=args.threads, device=args.device)
    # every split's plans build the graphs (leak-free: no evaluation example's own plan), as
    # for training and evaluation: loading dev alone would rebuild sparser graphs
    dataset = dataset_for(nav.model.config, args.data)
    if "dev" not in dataset.examples:
        raise NavplanError(f"no dev split in {dataset.root}: calibration is fitted on dev")
    print(f"translating dev ({len(dataset.examples['dev'])} examples, decoder {args.decoder}, "
          f"{CANDIDATES} beam candidates each) ...", file=sys.stderr)
    samples = {"dev": samples_of(nav, dataset.examples["dev"], dataset.maps, args.decoder)}
    cal, _ = fit(samples["dev"], args.decoder)
    for split in TEST_SPLITS:
        if split in dataset.examples:
            print(f"translating {split} (measured only) ...", file=sys.stderr)
            samples[split] = samples_of(nav, dataset.examples[split], dataset.maps,
                                        args.decoder)

    ckpt = read_checkpoint(model)
    ckpt["calibration"] = cal.to_dict()
    save_atomic(ckpt, out)

    tables = {split: {"step confidence": figures(None, s), "raw share": figures(Calibration(), s),
                      "calibrated": figures(cal, s)} for split, s in samples.items()}
    print(f"wrote {out}: {cal.method} calibration (T = {cal.temperature:.3f}), clarify margin "
          f"{cal.margin:.2f}")
    for split, t in tables.items():
        print(f"  {TEST_SPLITS.get(split, split):14s} ECE {t['raw share']['ece']:.3f} raw -> "
              f"{t['calibrated']['ece']:.3f} calibrated (per-step mean: "
              f"{t['step confidence']['ece']:.3f}); exact match {t['calibrated']['accuracy']:.3f}")
    if args.picture:
        picture({TEST_SPLITS.get(s, s): t for s, t in tables.items()}, args.picture)
        print(f"wrote {args.picture}")
    if report is not None:
        info = {"command": "navplan " + shlex.join(args.command_line),
                "commit": commit,
                "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
                "model": str(model), "out": str(out), "data": str(dataset.root),
                "graphs": dataset.graph_label, "decoder": args.decoder,
                "calibration": {k: v for k, v in cal.to_dict().items()
                                if k not in ("knots_x", "knots_y")},
                "splits": tables}
        # both or neither, each atomic (navplan.core.files): a table without its figures misleads
        write_all_atomic([(report.with_name(report.name + ".json"),
                           json.dumps(info, indent=1) + "\n"),
                          (report.with_name(report.name + ".md"), markdown(info))])
        print(f"wrote {report}.json, {report}.md")
    return 0


def _f(v, digits=3) -> str:
    return "-" if v is None else f"{v:.{digits}f}"


def markdown(info: dict) -> str:
    cal = info["calibration"]
    fitted = cal["fitted"]
    lines = [f"# Calibration of {Path(info['model']).name}", "",
             f"- command: `{info['command']}`", f"- commit: `{info['commit']}`",
             f"- date: {info['date']}", f"- data: {info['data']} ({info['graphs']}), "
             f"decoder {info['decoder']}", "",
             f"Fitted on dev only: **{cal['method']}** (temperature {cal['temperature']:.3f}), "
             f"chosen by 5-fold cross-validated ECE on dev "
             f"({', '.join(f'{m} {v:.3f}' for m, v in fitted['cross_validated_ece'].items())}). "
             f"Clarify margin **{cal['margin']:.2f}**: the gap between the chosen plan's "
             f"probability and the next one's below which the answer asks, the best F1 on dev "
             f"of asking against 'the chosen plan is wrong and the next one right'.", "",
             "## Expected calibration error (10 equal bins) and exact match", "",
             "| split | n | exact match | in the candidates | ECE per-step mean | ECE raw share "
             "| ECE calibrated (95% bootstrap) | mean confidence | clarify asked | clarify "
             "precision | clarify recall |", "|" + "---|" * 11]
    for split, t in info["splits"].items():
        c = t["calibrated"]
        q = c["clarify"]
        lo, hi = c["ece_95"]
        lines.append(f"| {TEST_SPLITS.get(split, split)} | {c['n']} | {_f(c['accuracy'])} | "
                     f"{_f(c['in_top'])} | {_f(t['step confidence']['ece'])} | "
                     f"{_f(t['raw share']['ece'])} | **{_f(c['ece'])}** ({_f(lo)}-{_f(hi)}) | "
                     f"{_f(c['mean_confidence'])} | {q['asked']}/{q['of']} | "
                     f"{_f(q['precision'])} | {_f(q['recall'])} |")
    lines += ["", "Dev ECE is in-sample (fitted there); its cross-validated figure is above. "
              "Exact match: the chosen plan is the gold plan. Clarify precision: of the "
              "questions asked, how many had the gold plan as the second option and not the "
              "first; recall: of those cases, how many were asked.", "",
              "## The clarify margin on dev: how often it asks, and how well", "",
              "| margin | asked | precision | recall | F1 |", "|---|---|---|---|---|"]
    for q in info["splits"]["dev"]["calibrated"]["clarify_curve"]:
        lines.append(f"| {q['margin']:.2f} | {q['asked']}/{q['of']} | {_f(q['precision'])} | "
                     f"{_f(q['recall'])} | {_f(q['f1'])} |")
    lines += ["", "## Reliability (calibrated): confidence bin, count, mean confidence, "
              "exact match", ""]
    for split, t in info["splits"].items():
        lines += [f"### {TEST_SPLITS.get(split, split)}", "", "| bin | n | confidence | "
                  "exact match |", "|---|---|---|---|"]
        for r in t["calibrated"]["reliability"]:
            lines.append(f"| {r['lo']:.1f}-{r['hi']:.1f} | {r['n']} | {_f(r['confidence'])} | "
                         f"{_f(r['accuracy'])} |")
        lines.append("")
    return "\n".join(lines) + "\n"


def samples_of(nav, examples, maps, decoder: str, batch_size: int = 64) -> list:
    """Translate ``examples`` (a split, on their own graphs) through ``nav.run``, the path every
    interface takes, and read each answer's candidates back as calibration Samples."""
    # the model's code (torch), loaded only once a command needs it, as in run()
    from ...api import MAX_ALTERNATIVES, Prepared
    from ...translate.calibration import Sample
    from ...data.dataset import example_graph
    prepared = [Prepared(ex.instruction, list(ex.tokens), example_graph(ex, maps), ex.start, [])
                for ex in examples]
    results = nav.run(prepared, decoder, batch_size=batch_size, alternatives=MAX_ALTERNATIVES)
    out = []
    for ex, r in zip(examples, results):
        gold = list(ex.behaviors)
        out.append(Sample([a["log_prob"] for a in r.alternatives],
                          [a["behaviors"] == gold for a in r.alternatives], r.step_confidence))
    return out
