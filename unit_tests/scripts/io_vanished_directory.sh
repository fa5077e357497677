# The output directory disappears while a run is going (removed by hand, a scratch purge): the
# run stops at its next new file with exit code 3 and one message naming the file and the
# reason, neither crashing nor hanging.
source "$(dirname "$0")/common.sh"

deck v.xml v 100000 10 0 "" 0 64
"$PBX" v.xml > v.log 2>&1 &
pid=$!
# Wait for the first checkpoint: the run is past its setup and writing (up to 120 s: a
# loaded machine can take tens of seconds to start it).
for _ in $(seq 2400); do
  [ -e v/checkpoint_000010.h5 ] && break
  kill -0 $pid 2> /dev/null || break
  sleep 0.05
done
[ -e v/checkpoint_000010.h5 ] || { kill -9 $pid; cat v.log; fail "no first checkpoint"; }
remove_while_written v $pid
# It must stop by itself within a minute (a hang would be killed and fail the test).
for _ in $(seq 600); do
  kill -0 $pid 2> /dev/null || break
  sleep 0.1
done
if kill -0 $pid 2> /dev/null; then
  kill -9 $pid
  fail "still running a minute after its directory went"
fi
wait $pid
code=$?
cat v.log
[ $code -eq 3 ] || fail "exit code $code, expected 3"
[ "$(grep -c 'pbxshock: run failed' v.log)" -eq 1 ] || fail "expected one error line"
grep -qE "^pbxshock: run failed: cannot (create|write|rename) v/[a-z_0-9.]+h5(.partial)?.*: No such file or directory" v.log ||
  fail "the message does not name the file and the missing directory"
! grep -qiE 'segmentation|signal|terminate called|HDF5-DIAG' v.log || fail "a crash or HDF5's own stack"
echo "PASS"
