#!/bin/bash
# The landmarks lever on the strict footing (Config.landmark_evidence = train: training graphs'
# landmarks placed from train plans only, dev and test graphs' from train and dev, never a
# test plan): phase 1 as scripts/train_names.sh trains it (configs/names/names-location.json,
# 30 epochs), then phase 2 with landmarks placed that way
# (configs/names/names-location-landmarks-both-train-evidence.json, 6 epochs), seeds 1 and 2
# side by side, one thread each. Rerunning resumes what is unfinished. Then
#   navplan reproduce --models multihead --seeds 1 2 --decoders masked beam --no-ensemble \
#     --config configs/names/names-location-landmarks-both-train-evidence.json --epochs 6 \
#     --patience 20 --threads 1 --runs runs/names-lm-strict --out results/names-landmarks-strict \
#     --compare results/names/results.json
# finds the runs complete and writes the table; scripts/names_verdicts.py pairs it on dev.
#   scripts/train_landmarks_strict.sh [EPOCHS [FT_EPOCHS]]
cd "$(dirname "$0")/.."  # the repository root
EPOCHS=${1:-30}
FT=${2:-6}
NAVPLAN=${NAVPLAN:-.venv/bin/navplan}
mkdir -p runs/names/layout runs/names-lm-strict/layout
EVENTS=runs/names-lm-strict/schedule.events
source scripts/train_run.sh
chain() { # seed
  train configs/names/names-location.json runs/names multihead $1 $EPOCHS &&
  train configs/names/names-location-landmarks-both-train-evidence.json runs/names-lm-strict \
      multihead $1 $FT runs/names/layout/multihead-s$1/best.pt
}
chain 1 &
chain 2 &
wait
echo "$(date -u +%FT%TZ) all done" >> runs/names-lm-strict/schedule.events
