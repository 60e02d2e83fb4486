#!/bin/bash
# How the runs of results/layout-dev-chosen/ were trained: the dev-chosen settings
# (configs/dev-chosen.json: the three switches of results/ablation.md that gained more than
# seed noise), 3 seeds per model, 30 epochs (at batch 128, as many optimizer steps as the
# earlier 60 epochs at batch 256). Two `navplan train` chains of one thread each side by side
# on the 2 cores, into the run directories that
#   navplan reproduce --seeds 1 2 3 --config configs/dev-chosen.json --epochs 30 \
#       --patience 20 --threads 2 --runs runs/fidelity --out results/<graphs>-dev-chosen [--graphs coarse]
# then finds complete. Rerunning this script resumes whatever is unfinished.
#   scripts/train_fidelity.sh [layout|coarse]     (default layout; both leak-free)
cd "$(dirname "$0")/.."  # the repository root
GRAPHS=${1:-layout}
R=runs/fidelity/$GRAPHS
mkdir -p $R
train() { # model seed
  # --resume only where a run has begun: resuming a missing run is refused
  local resume=; [ -f $R/$1-s$2/last.pt ] && resume=--resume
  .venv/bin/navplan train --config configs/dev-chosen.json --graphs $GRAPHS --arch $1 \
      --seed $2 --epochs 30 --patience 20 --threads 1 --out $R/$1-s$2 $resume \
      >> $R/$1-s$2.log 2>&1
  local rc=$?   # before $(date) resets it
  echo "$(date -u +%FT%TZ) $1-s$2 exited rc=$rc" >> $R/schedule.events
}
( train multihead 1; train baseline 2; train multihead 3 ) &
( train baseline 1; train multihead 2; train baseline 3 ) &
wait
echo "$(date -u +%FT%TZ) all done" >> $R/schedule.events
