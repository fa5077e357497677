# A run that hits a file-size limit (ulimit -f) stops with exit code 3 and one message naming
# the file and the reason, whichever file it is: a CSV series that outgrows the limit, a
# checkpoint, a field dump. The checkpoints written before stay complete (a failed one leaves
# no .partial behind and replaces nothing), and a restart from the output directory (its
# latest checkpoint) ends bit for bit where an uninterrupted run ends, with the same time series.
# File sizes of this 32 x 32 deck: fields 68 kB, checkpoints 50 kB, deck_defaulted.xml 28 kB,
# the 40-point probe 9 kB per step.
source "$(dirname "$0")/common.sh"

# expect_failure LOG REGEX: exit code 3 was checked by the caller; the message appears once,
# and nothing crashed on the way out.
expect_message() {
  cat "$1"
  [ "$(grep -cE "$2" "$1")" -eq 1 ] || fail "expected one line matching '$2' in $1"
  [ "$(grep -c 'pbxshock: run failed' "$1")" -eq 1 ] || fail "expected one error line in $1"
  ! grep -qiE 'segmentation|signal|terminate called|HDF5-DIAG' "$1" || fail "a crash or HDF5's own stack in $1"
}

# run_limited KB LOG DECK: the deck under a file-size limit of KB kB; returns its exit code.
run_limited() {
  ( ulimit -f "$1"; "$PBX" "$3" ) > "$2" 2>&1
}

expect_intact_checkpoints() {
  ls "$1"/*.partial 2> /dev/null && fail "a .partial checkpoint was left in $1"
  for c in "$1"/checkpoint_*.h5; do
    "$COMPARE" "$c" "$c" 0 > /dev/null || fail "$c does not read back"
  done
}

# finish DIR DECK_OPTIONS...: restarts DIR from its latest checkpoint without a limit.
finish_and_compare() {
  local dir=$1 ref=$2
  deck "$dir.restart.xml" "$dir" 30 3 "$3" "$dir" "$4" 32
  "$PBX" "$dir.restart.xml" > "$dir.restart.log" 2>&1 || { cat "$dir.restart.log"; fail "the restart of $dir failed"; }
  "$COMPARE" "$ref/checkpoint_000030.h5" "$dir/checkpoint_000030.h5" 0 || fail "$dir ends elsewhere than $ref"
  cmp "$ref/history.csv" "$dir/history.csv" || fail "$dir/history.csv differs from $ref's"
}

# Uninterrupted references: with dumps every 0.02 s and a probe, and without either.
deck ref.xml ref 30 3 0.02 "" 40 32
"$PBX" ref.xml > ref.log 2>&1 || { cat ref.log; fail "reference run"; }
deck ref_plain.xml ref_plain 30 3 0 "" 0 32
"$PBX" ref_plain.xml > ref_plain.log 2>&1 || { cat ref_plain.log; fail "plain reference run"; }

# 1. The probe file outgrows a 150 kB limit after ~16 steps.
deck a.xml a 30 3 0.02 "" 40 32
run_limited 150 a.log a.xml
code=$?
[ $code -eq 3 ] || { cat a.log; fail "probe file past the limit: exit code $code, expected 3"; }
expect_message a.log "^pbxshock: run failed: cannot write a/probe_line.csv: File too large$"
ls a/checkpoint_*.h5 > /dev/null || fail "no checkpoint before the failure"
expect_intact_checkpoints a
finish_and_compare a ref 0.02 40
cmp ref/probe_line.csv a/probe_line.csv || fail "a/probe_line.csv differs from the reference's"

# 2. A checkpoint does not fit a 40 kB limit: the restarted run fails at its first checkpoint
#    (step 15) and the checkpoint of step 12 is the one to go on from.
deck b1.xml b 12 3 0 "" 0 32
"$PBX" b1.xml > b1.log 2>&1 || { cat b1.log; fail "first part of b"; }
deck b2.xml b 30 3 0 b 0 32
run_limited 40 b2.log b2.xml
code=$?
[ $code -eq 3 ] || { cat b2.log; fail "checkpoint past the limit: exit code $code, expected 3"; }
expect_message b2.log "^pbxshock: run failed: cannot write b/checkpoint_000015.h5.partial: File too large \(the file-size limit, ulimit -f, is 40960 bytes\), while .*"
[ -e b/checkpoint_000015.h5 ] && fail "the failed checkpoint exists"
expect_intact_checkpoints b
"$COMPARE" ref_plain/checkpoint_000012.h5 b/checkpoint_000012.h5 0 > /dev/null || fail "checkpoint 12 changed"
finish_and_compare b ref_plain 0 0

# 3. A field dump does not fit a 60 kB limit (checkpoints do): the restarted run fails at its
#    next dump.
deck c1.xml c 12 3 0.02 "" 0 32
"$PBX" c1.xml > c1.log 2>&1 || { cat c1.log; fail "first part of c"; }
deck c2.xml c 30 3 0.02 c 0 32
run_limited 60 c2.log c2.xml
code=$?
[ $code -eq 3 ] || { cat c2.log; fail "field dump past the limit: exit code $code, expected 3"; }
expect_message c2.log "^pbxshock: run failed: cannot write c/fields_0000[0-9][0-9].h5: File too large \(the file-size limit, ulimit -f, is 61440 bytes\), while .*"
expect_intact_checkpoints c
finish_and_compare c ref 0.02 0
echo "PASS"
