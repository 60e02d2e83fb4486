#!/bin/bash
# Evaluates the runs of scripts/train_names.sh (layout rebuilt graphs, leak-free):
#   1. results/names: the fine-tuned multi-head runs (phase 2, runs/names-ft) with every decoder
#      on dev, Test-Repeated and Test-New and the seeds' ensemble, beside the reference runs of
#      results/layout-dev-chosen (30 epochs, no names); results/names-baseline: the baseline's
#      phase 2 (the same levers and epochs) beside them;
#   2. results/names-phase1: phase 1 (runs/names: names and location input, 30 epochs) of both
#      models, the same epochs and levers, with the paired test of multi-head over baseline;
#   3. the lever tried on phase 2's multi-head runs: results/names-landmarks (landmarks read
#      as names, runs/names-lm);
#   4. each phase and model on the hand-written floors of data/floors (a dev set), masked greedy
#      and the names rule;
#   5. what ids never seen in training cost the best dev seed of phase 2 and of the landmarks
#      lever (scripts/unseen_names.py), and what maps with every door cost (scripts/dense_maps.py);
#   6. the paired tests of each lever against its reference (scripts/names_verdicts.py).
# SEEDS: the multi-head model's phase 2; PAIR_SEEDS: both models' phase 1, the baseline's
# phase 2 and the levers of step 3.
#   SEEDS="1 2 3" PAIR_SEEDS="1 2" scripts/evaluate_names.sh
set -euo pipefail
cd "$(dirname "$0")/.."  # the repository root
NAVPLAN=${NAVPLAN:-.venv/bin/navplan}
PYTHON=${PYTHON:-.venv/bin/python}
SEEDS=${SEEDS:-1 2 3}
PAIR_SEEDS=${PAIR_SEEDS:-1 2}
OUT=results/names
mkdir -p $OUT/floors
# shellcheck disable=SC2086  # SEEDS is a list
$NAVPLAN reproduce --models multihead --seeds $SEEDS --decoders greedy masked beam masked-names \
    --config configs/names/names-location-both.json --epochs 6 --patience 20 --threads 1 \
    --runs runs/names-ft --out $OUT --compare results/layout-dev-chosen/results.json
# shellcheck disable=SC2086
$NAVPLAN reproduce --models baseline --seeds $PAIR_SEEDS --decoders masked --no-ensemble \
    --config configs/names/names-location-both.json --epochs 6 --patience 20 --threads 1 \
    --runs runs/names-ft --out results/names-baseline --compare results/names-phase1/results.json
# shellcheck disable=SC2086
$NAVPLAN reproduce --models multihead baseline --seeds $PAIR_SEEDS --decoders masked beam \
    --config configs/names/names-location.json --epochs 30 --patience 20 --threads 1 \
    --runs runs/names --out results/names-phase1 --compare results/layout-dev-chosen/results.json
# shellcheck disable=SC2086
$NAVPLAN reproduce --models multihead --seeds $PAIR_SEEDS --decoders masked beam --no-ensemble \
    --config configs/names/names-location-landmarks-both.json --epochs 6 --patience 20 \
    --threads 1 --runs runs/names-lm --out results/names-landmarks --compare $OUT/results.json
floors() { # runs-dir model seed
  for decoder in masked masked-names; do
    $NAVPLAN evaluate --floors --model runs/$1/layout/$2-s$3/best.pt --decoder $decoder \
        --json $OUT/floors/$1-$2-s$3-$decoder.json > /dev/null
  done
}
for seed in $SEEDS; do floors names-ft multihead $seed; done
for seed in $PAIR_SEEDS; do
  for run in "names multihead" "names baseline" "names-ft baseline" "names-lm multihead"; do
    # shellcheck disable=SC2086
    floors $run $seed
  done
done
# the best dev seed of the multi-head model, as the bundled model is chosen: dev M@0 (masked
# greedy), ties broken by the hand-written floors (also dev); of phase 2, and of the landmarks
# lever (the configuration dev chose: the bundled model)
best() { # results-dir floors-prefix
  $PYTHON -c "
import json
r = json.load(open('$1/results.json'))['figures']
def floors(s): return json.load(open(f'$OUT/floors/$2-{s}-masked.json'))['all']['M@0']
seeds = [s for s in r if s.startswith('multihead-s')]
print(max(seeds, key=lambda s: (r[s]['masked']['dev']['M@0'], floors(s))))"
}
best_ft=$(best $OUT names-ft)
best_lm=$(best results/names-landmarks names-lm)
$PYTHON scripts/unseen_names.py --model runs/names-ft/layout/$best_ft/best.pt \
    --out $OUT/unseen-names-$best_ft.json
$PYTHON scripts/unseen_names.py --model runs/names-lm/layout/$best_lm/best.pt \
    --out results/names-landmarks/unseen-names-$best_lm.json
# shellcheck disable=SC2046
$PYTHON scripts/dense_maps.py $(for s in $SEEDS; do echo runs/names-ft/layout/multihead-s$s/best.pt; done) \
    --split dev --variants sparse graph-sides --json $OUT/dense-dev.json
# shellcheck disable=SC2046
$PYTHON scripts/dense_maps.py $(for s in $PAIR_SEEDS; do echo runs/names-lm/layout/multihead-s$s/best.pt; done) \
    --split dev --variants sparse graph-sides --json results/names-landmarks/dense-dev.json
# shellcheck disable=SC2086
$PYTHON scripts/names_verdicts.py --seeds $SEEDS --pair-seeds $PAIR_SEEDS
# the error analysis by instruction kind (cf-only errors: wrong only in the number of cf steps)
for split in dev test test_diff_maps; do
  # shellcheck disable=SC2046
  $PYTHON scripts/error_analysis.py --gold ../shared/zang2018/$split.answer \
      --instructions ../shared/zang2018/$split.instruction \
      --pred $(for s in $SEEDS; do echo $OUT/predictions/layout-multihead-s$s-masked-$split.txt; done)
done > $OUT/errors.txt
