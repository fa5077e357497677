# A run whose memory estimate fits the node but whose allocations fail all the same (here an
# address-space limit, ulimit -v; elsewhere a job's memory limit or another process) stops
# during its setup with exit code 2, one line naming Mesh and the memory it needed, and no
# output: std::bad_alloc and Kokkos' failed allocations are caught and agreed on by all ranks.
source "$(dirname "$0")/common.sh"

# 2048 x 2048 cells: about 0.9 GB, beyond a 600 MB address space, well within the node.
deck big.xml big 10 0 0 "" 0 2048
sed -i 's|<Parameter name="cells_y" type="int" value="2048"/>|&<Parameter name="patch_cells_x" type="int" value="256"/><Parameter name="patch_cells_y" type="int" value="256"/>|' big.xml
( ulimit -v 600000; "$PBX" big.xml ) > big.log 2>&1
code=$?
cat big.log
[ $code -eq 2 ] || fail "exit code $code, expected 2"
[ "$(wc -l < big.log)" -eq 1 ] || fail "expected one line"
grep -qE "^pbxshock: input error: Mesh: out of memory while allocating the run \(about [0-9.]+ [MG]B per rank\)" big.log ||
  fail "the message does not say what ran out"
[ -e big ] && fail "output written"
echo "PASS"
