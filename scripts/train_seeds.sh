#!/bin/bash
# How the seed-2 and seed-3 runs of results/ were trained: two `navplan train` processes of one
# thread each side by side on a 2-core machine, each chain starting its next run when one ends
# (runs already begun resume). These are the run
# directories `navplan reproduce --seeds 1 2 3 --epochs 60 --patience 20` then finds complete.
# Each resumption is logged in runs/reproduce/<run>.restarts; exits in runs/schedule.events.
cd "$(dirname "$0")/.."  # the repository root (the run itself was started from there)
R=runs/reproduce
train() { # model seed threads resume?
  local m=$1 s=$2 t=$3 r=$4
  [ -n "$r" ] && echo "resumed after epoch $(($(wc -l < $R/$m-s$s/log.csv)-1)) at $(date -u +%FT%TZ) with --threads $t --patience 20" >> $R/$m-s$s.restarts
  .venv/bin/navplan train --arch $m --seed $s --epochs 60 --patience 20 --threads $t --out $R/$m-s$s $r >> $R/$m-s$s.log 2>&1
  local rc=$?   # before $(date) resets it
  echo "$(date -u +%FT%TZ) $m-s$s exited rc=$rc" >> runs/schedule.events
}
( train baseline 2 1 --resume; train multihead 3 1 ) &
( train multihead 2 1 --resume; train baseline 3 1 ) &
wait
echo "$(date -u +%FT%TZ) all done" >> runs/schedule.events
