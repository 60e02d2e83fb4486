# One `navplan train` run of a chain, for the training scripts that source this file
# (scripts/train_names.sh, scripts/train_landmarks_strict.sh): layout rebuilt graphs, patience
# 20, one thread; it resumes a run that has begun and starts one from an init checkpoint only
# where none has. Each run's exit is appended to $EVENTS.
#   train CONFIG RUNS-DIR MODEL SEED EPOCHS [INIT-CHECKPOINT]
train() {
  local out=$2/layout/$3-s$4 resume= init=
  # --resume only where a run has begun: resuming a missing run is refused
  [ -f $out/last.pt ] && resume=--resume
  [ -n "$6" ] && [ -z "$resume" ] && init="--init-from $6"
  $NAVPLAN train --config $1 --graphs layout --arch $3 --seed $4 --epochs $5 --patience 20 \
      --threads 1 --out $out $resume $init >> $out.log 2>&1
  local rc=$?
  echo "$(date -u +%FT%TZ) $out exited rc=$rc" >> $EVENTS
  return $rc
}
