#!/bin/bash
# How the runs of the names table are trained (results/names.md): configs/names/names-location.json
# (the dev-chosen settings plus name grounding and the location input), layout rebuilt graphs,
# leak-free, both models, 3 seeds, EPOCHS each (default 30: the epochs of the dev-chosen
# reference runs in results/layout-dev-chosen, which the paired tests compare against). Two
# `navplan train` chains of one thread each side by side on the 2 cores. Rerunning resumes
# whatever is unfinished. Then
#   navplan reproduce --seeds 1 2 3 --config configs/names/names-location.json --epochs 30 \
#       --patience 20 --threads 2 --runs runs/names --out results/names-final \
#       --compare results/layout-dev-chosen/results.json
# finds the runs complete and evaluates them.
#   scripts/train_names.sh [EPOCHS [CONFIG [RUNS]]]
cd "$(dirname "$0")/.."  # the repository root
EPOCHS=${1:-30}
CONFIG=${2:-configs/names/names-location.json}
R=${3:-runs/names}/layout
NAVPLAN=${NAVPLAN:-.venv/bin/navplan}
mkdir -p $R
train() { # model seed
  # --resume only where a run has begun: resuming a missing run is refused
  local resume=; [ -f $R/$1-s$2/last.pt ] && resume=--resume
  $NAVPLAN train --config $CONFIG --graphs layout --arch $1 --seed $2 --epochs $EPOCHS \
      --patience 20 --threads 1 --out $R/$1-s$2 $resume >> $R/$1-s$2.log 2>&1
  echo "$(date -u +%FT%TZ) $1-s$2 exited rc=$?" >> $R/schedule.events
}
( train multihead 1; train multihead 3; train baseline 2 ) &
( train multihead 2; train baseline 1; train baseline 3 ) &
wait
echo "$(date -u +%FT%TZ) all done" >> $R/schedule.events
