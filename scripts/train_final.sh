#!/bin/bash
# How the runs of the final table are trained: the dev-chosen settings
# (configs/dev-chosen.json; no counting lever beat it on dev, results/counting.md), layout
# rebuilt graphs, leak-free, 3 seeds per model at batch 128. The multi-head model trains
# MH_EPOCHS (default 60: twice the 30 of results/layout-dev-chosen, whose dev M@0 was still
# rising); the baseline keeps BL_EPOCHS (default 30), because 6 runs x 60 epochs (about 6 h of
# the 2 cores) do not fit in one sitting and the multi-head seeds get the
# longer schedule first. Two `navplan train` chains of one thread each side by side on the 2
# cores: seeds 1 and 2 of both models first (about 2 h 10 min with the machine shared), so a
# 2-seed table can be made first, then seed 3. Rerunning resumes whatever is
# unfinished. Then
#   navplan reproduce --seeds 1 2 [3] --config configs/dev-chosen.json --epochs 60 \
#       --epochs-of baseline=30 --patience 20 --threads 2 --runs runs/final --out results/layout-final
# finds the runs complete and evaluates them.
#   scripts/train_final.sh [MH_EPOCHS [BL_EPOCHS]]
cd "$(dirname "$0")/.."  # the repository root
MH_EPOCHS=${1:-60}
BL_EPOCHS=${2:-30}
R=runs/final/layout
mkdir -p $R
train() { # model seed epochs
  # --resume only where a run has begun: resuming a missing run is refused
  local resume=; [ -f $R/$1-s$2/last.pt ] && resume=--resume
  .venv/bin/navplan train --config configs/dev-chosen.json --graphs layout --arch $1 \
      --seed $2 --epochs $3 --patience 20 --threads 1 --out $R/$1-s$2 $resume \
      >> $R/$1-s$2.log 2>&1
  local rc=$?   # before $(date) resets it
  echo "$(date -u +%FT%TZ) $1-s$2 exited rc=$rc" >> $R/schedule.events
}
( train multihead 1 $MH_EPOCHS; train baseline 1 $BL_EPOCHS; train multihead 3 $MH_EPOCHS ) &
( train multihead 2 $MH_EPOCHS; train baseline 2 $BL_EPOCHS; train baseline 3 $BL_EPOCHS ) &
wait
echo "$(date -u +%FT%TZ) all done" >> $R/schedule.events
