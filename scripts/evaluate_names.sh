#!/bin/bash
# Evaluates the runs of scripts/train_names.sh into results/names/ (layout rebuilt graphs,
# leak-free):
#   1. the table: the fine-tuned runs (phase 2, runs/names-ft) with every decoder on dev,
#      Test-Repeated and Test-New, the seeds' ensemble, the paired test of the two models, beside
#      the reference runs of results/layout-dev-chosen (30 epochs, no names);
#   2. phase 1 (runs/names, before the complete floors) on dev, for the paired tests of each phase
#      against the one before it (scripts/paired_test.py on the prediction files);
#   3. both phases on the hand-written floors of data/floors (a dev set), masked greedy and the
#      names rule;
#   4. what ids never seen in training cost the best dev seed (scripts/unseen_names.py).
#   MODELS="multihead baseline" SEEDS="1 2" scripts/evaluate_names.sh
set -euo pipefail
cd "$(dirname "$0")/.."  # the repository root
NAVPLAN=${NAVPLAN:-.venv/bin/navplan}
PYTHON=${PYTHON:-.venv/bin/python}
MODELS=${MODELS:-multihead baseline}
SEEDS=${SEEDS:-1 2}
OUT=results/names
mkdir -p $OUT/phase1 $OUT/floors
# shellcheck disable=SC2086  # MODELS and SEEDS are lists
$NAVPLAN reproduce --models $MODELS --seeds $SEEDS --decoders greedy masked beam masked-names \
    --config configs/names/names-location-both.json --epochs 6 --patience 20 --threads 1 \
    --runs runs/names-ft --out $OUT --compare results/layout-dev-chosen/results.json
for model in $MODELS; do
  for seed in $SEEDS; do
    run=$model-s$seed
    $NAVPLAN evaluate --model runs/names/layout/$run/best.pt --split dev --decoder masked \
        --out $OUT/phase1/$run
    for phase in names names-ft; do
      for decoder in masked masked-names; do
        $NAVPLAN evaluate --floors --model runs/$phase/layout/$run/best.pt --decoder $decoder \
            --json $OUT/floors/$phase-$run-$decoder.json > /dev/null
      done
    done
  done
done
# the best dev seed of the multi-head model (masked greedy), as the bundled model is chosen
best=$($PYTHON -c "
import json
r = json.load(open('$OUT/results.json'))['figures']
seeds = [s for s in r if s.startswith('multihead-s')]
print(max(seeds, key=lambda s: r[s]['masked']['dev']['M@0']))")
$PYTHON scripts/unseen_names.py --model runs/names-ft/layout/$best/best.pt \
    --out $OUT/unseen-names-$best.json
