#!/bin/bash
# How the runs of the names table are trained (results/README.md, "Reading names"): layout
# rebuilt graphs, leak-free, in two phases (the multi-head model 3 seeds, the baseline 3):
#   1. configs/names/names-location.json (the dev-chosen settings plus name grounding and the
#      location input), 30 epochs: the epochs of the dev-chosen reference runs
#      (results/layout-dev-chosen), which the paired tests compare against;
#   2. from phase 1's best checkpoint, FT_EPOCHS more epochs (default 6) with complete floors
#      mixed in (configs/names/names-location-both.json: counterfactual and generated floors,
#      half the train set again each epoch). Complete floors from the start cost 4-5x an
#      epoch here (each counterfactual example has a map of its own), so they are a fine-tuning
#      phase; `control` trains phase 2 without them, to tell the floors from the extra epochs,
#      and `landmarks` trains phase 2 with landmarks read as names (the landmarks lever).
# Two `navplan train` chains of one thread each side by side on the 2 cores; rerunning resumes
# whatever is unfinished. Then scripts/evaluate_names.sh evaluates them (its `navplan
# reproduce` calls find the runs complete).
#   scripts/train_names.sh [EPOCHS [FT_EPOCHS]]
cd "$(dirname "$0")/.."  # the repository root
EPOCHS=${1:-30}
FT=${2:-6}
NAVPLAN=${NAVPLAN:-.venv/bin/navplan}
mkdir -p runs/names/layout runs/names-ft/layout runs/names-more/layout
EVENTS=runs/names/schedule.events
source scripts/train_run.sh
base() { train configs/names/names-location.json runs/names $1 $2 $EPOCHS; }
tune() { train configs/names/names-location-both.json runs/names-ft $1 $2 $FT \
             runs/names/layout/$1-s$2/best.pt; }
control() { train configs/names/names-location.json runs/names-more $1 $2 $FT \
                runs/names/layout/$1-s$2/best.pt; }
# the landmarks lever: phase 2 with landmarks read as names (Config.landmarks, name_landmarks);
# its tables grow from phase 1's checkpoint, starting from its function (navplan.experiments.train.start_from)
landmarks() { train configs/names/names-location-landmarks-both.json runs/names-lm $1 $2 $FT \
                  runs/names/layout/$1-s$2/best.pt; }
( base multihead 1; tune multihead 1; base multihead 3; tune multihead 3; landmarks multihead 2
  ) &
( base multihead 2; tune multihead 2; base baseline 1; tune baseline 1; base baseline 2
  tune baseline 2; landmarks multihead 1 ) &
# (not run: `control` for seeds 1 and 2; the baseline's seed 3 was trained later, one chain:
#  base baseline 3; tune baseline 3 — then `navplan reproduce --models baseline --seeds 3 ...
#  --out results/names-baseline-s3` and scripts/merge_seeds.py joined it to seeds 1-2)
# (the runs of each chain were trained over several sittings; rerun, the chains find them done)
wait
echo "$(date -u +%FT%TZ) all done" >> runs/names/schedule.events
