# A run killed with SIGKILL at random moments, five times, each time restarted from its output
# directory (Output/restart_from names the directory: the latest complete checkpoint), ends bit
# for bit where an uninterrupted run ends, with the same history.csv row for row. Checkpoints
# every 2 steps, so that kills land between, before and during checkpoint writes; a kill
# during one leaves only a .partial, which the restart must pass over (one is also planted).
# The seed of the random moments is printed; KILL_SEED=... repeats them.
source "$(dirname "$0")/common.sh"

steps=500
seed=${KILL_SEED:-$RANDOM}
RANDOM=$seed
echo "seed $seed"

deck ref.xml ref $steps 0 0.05 "" 0 96
"$PBX" ref.xml > ref.log 2>&1 || { cat ref.log; fail "reference run"; }

# The moments: the first kill during the start-up or the first steps (0.05 s to 0.6 s after
# the start), the other four once the run has passed a random step (four distinct steps in
# increasing order), plus 0 to 40 ms, so that they fall anywhere in a step or a checkpoint
# write. Waiting for steps rather than for seconds keeps the kills inside the run however
# fast the machine is.
targets=$(for _ in 1 2 3 4; do echo $((20 + RANDOM % (steps - 60))); done | sort -n | uniq | tr '\n' ' ')
[ "$(echo $targets | wc -w)" -eq 4 ] || targets="60 170 280 390"
echo "kill after the start-up, then after steps: $targets"

latest_step() {
  local latest
  latest=$(ls k/checkpoint_*.h5 2> /dev/null | tail -1)
  [ -n "$latest" ] && echo "$latest" | sed 's/.*checkpoint_0*\([0-9][0-9]*\)\.h5/\1/' || echo -1
}

kills=0
for target in start $targets; do
  if [ "$(latest_step)" -ge 0 ]; then from=k; else from=""; fi
  deck k$kills.xml k $steps 2 0.05 "$from" 0 96
  "$PBX" k$kills.xml > k$kills.log 2>&1 &
  pid=$!
  if [ "$target" = start ]; then
    sleep "0.$(printf %02d $((5 + RANDOM % 56)))"
  else
    while [ "$(latest_step)" -lt "$target" ] && kill -0 $pid 2> /dev/null; do sleep 0.01; done
    sleep "0.0$(printf %02d $((RANDOM % 41)))"
  fi
  if kill -9 $pid 2> /dev/null; then
    kills=$((kills + 1))
    echo "kill $kills (target $target): latest checkpoint step $(latest_step), $(ls k/*.partial 2> /dev/null | wc -l) .partial file(s)"
  fi
  wait $pid 2> /dev/null
done
[ $kills -eq 5 ] || fail "only $kills kills landed while the run was going"

# A .partial of a later step, as a kill during a write leaves it: it must be passed over.
echo "not an HDF5 file" > k/checkpoint_999998.h5.partial
if ls k/checkpoint_*.h5 > /dev/null 2>&1; then from=k; else from=""; fi
deck final.xml k $steps 2 0.05 "$from" 0 96
"$PBX" final.xml > final.log 2>&1 || { cat final.log; fail "the last restart failed"; }
cat final.log
ref_last=ref/checkpoint_$(printf %06d $steps).h5
"$COMPARE" "$ref_last" "k/checkpoint_$(printf %06d $steps).h5" 0 || fail "the killed and restarted run ends elsewhere"
cmp ref/history.csv k/history.csv || fail "history.csv differs from the uninterrupted run's"
rm -rf k ref  # 40 MB of checkpoints
echo "PASS ($kills kills)"
