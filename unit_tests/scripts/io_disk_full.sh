# A run whose disk fills up stops with exit code 3 and one message naming the file and
# "No space left on device"; the checkpoints written before stay complete, and a restart
# from them (on a disk with room) ends bit for bit where an uninterrupted run ends.
# The full disk is a 400 kB tmpfs mounted under the work folder, so this needs the right to
# mount (root, as in CI); without it the test is skipped (exit 77, ctest's SKIP_RETURN_CODE).
# File sizes of this 32 x 32 deck: fields 68 kB, checkpoints 50 kB, deck_defaulted.xml 28 kB.
source "$(dirname "$0")/common.sh"

mkdir -p disk
if ! mount -t tmpfs -o size=400k pbxshock-disk-full-test disk 2> mount.log; then
  cat mount.log
  echo "SKIP: cannot mount a small tmpfs here (needs root)"
  exit 77
fi
trap 'cd "$WORK" && umount disk 2> /dev/null' EXIT

deck ref.xml ref 30 3 0.02 "" 0 32
"$PBX" ref.xml > ref.log 2>&1 || { cat ref.log; fail "reference run"; }

deck full.xml disk/run 30 3 0.02 "" 0 32
"$PBX" full.xml > full.log 2>&1
code=$?
cat full.log
[ $code -eq 3 ] || fail "disk full: exit code $code, expected 3"
[ "$(grep -cE '^pbxshock: run failed: cannot write disk/run/[a-z_0-9.]+: No space left on device' full.log)" -eq 1 ] ||
  fail "expected one line naming the file and 'No space left on device'"
[ "$(grep -c 'pbxshock: run failed' full.log)" -eq 1 ] || fail "expected one error line"
! grep -qiE 'segmentation|signal|terminate called|HDF5-DIAG' full.log || fail "a crash or HDF5's own stack"
ls disk/run/*.partial 2> /dev/null && fail "a .partial checkpoint was left on the full disk"
# A failed field dump is removed (it would not open).
failed=$(sed -n 's/^pbxshock: run failed: cannot write \(disk\/run\/fields_[0-9]*\.h5\):.*/\1/p' full.log)
[ -z "$failed" ] || [ ! -e "$failed" ] || fail "the failed field dump $failed was left behind"
ls disk/run/checkpoint_*.h5 > /dev/null 2>&1 || fail "no checkpoint before the disk filled"
for c in disk/run/checkpoint_*.h5; do
  "$COMPARE" "$c" "$c" 0 > /dev/null || fail "$c does not read back"
  "$COMPARE" "ref/$(basename "$c")" "$c" 0 > /dev/null || fail "$c differs from the reference's"
done

# Move the run to a disk with room and finish it from its latest checkpoint.
cp -r disk/run moved
deck moved.xml moved 30 3 0.02 moved 0 32
"$PBX" moved.xml > moved.log 2>&1 || { cat moved.log; fail "the restart failed"; }
"$COMPARE" ref/checkpoint_000030.h5 moved/checkpoint_000030.h5 0 || fail "the restarted run ends elsewhere"
cmp ref/history.csv moved/history.csv || fail "history.csv differs from the reference's"
echo "PASS"
