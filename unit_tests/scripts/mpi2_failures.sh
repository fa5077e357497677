# The same failures on 2 ranks: a run that cannot start gives exit code 2 and its message once
# (every rank throws the same InputError), the output directory vanishing mid-run gives exit
# code 3 and one message (creating a file is collective, so every rank agrees), a file-size
# limit gives exit code 3 with the message of the rank that met it (then MPI_Abort). None hangs.
source "$(dirname "$0")/common.sh"
[ -n "$MPIEXEC" ] || fail "no mpiexec given"
export OMP_NUM_THREADS=1 OMP_PROC_BIND=false
mpi2() { timeout 120 "$MPIEXEC" --allow-run-as-root --oversubscribe -np 2 "$PBX" "$@"; }

# exactly_once LOG TEXT
exactly_once() {
  [ "$(grep -cF -- "$2" "$1")" -eq 1 ] || { cat "$1"; fail "expected \"$2\" once in $1"; }
}

# 1. A mesh beyond the node's memory: both ranks' share is counted on this node.
deck huge.xml huge 10 0 0 "" 0 1048576
sed -i 's|<Parameter name="cells_y" type="int" value="1048576"/>|&<Parameter name="patch_cells_x" type="int" value="4096"/><Parameter name="patch_cells_y" type="int" value="4096"/>|' huge.xml
mpi2 huge.xml > huge.log 2>&1
code=$?
[ $code -eq 2 ] || { cat huge.log; fail "huge mesh: exit code $code, expected 2"; }
exactly_once huge.log "of memory on this node for its 2 ranks"
[ -e huge ] && fail "huge mesh: output written"

# 2. The output directory is a file.
echo x > a_file
deck file.xml a_file 10 0 0 "" 0 32
mpi2 file.xml > file.log 2>&1
code=$?
[ $code -eq 2 ] || { cat file.log; fail "directory is a file: exit code $code, expected 2"; }
exactly_once file.log 'pbxshock: input error: Output/directory: "a_file" exists and is not a directory'

# 3. The output directory goes away mid-run.
deck v.xml v 100000 10 0 "" 0 64
mpi2 v.xml > v.log 2>&1 &
pid=$!
# Up to 120 s for the first checkpoint: starting 2 ranks on a loaded machine can take long.
for _ in $(seq 2400); do
  [ -e v/checkpoint_000010.h5 ] && break
  kill -0 $pid 2> /dev/null || break
  sleep 0.05
done
[ -e v/checkpoint_000010.h5 ] || { kill $pid; cat v.log; fail "no first checkpoint"; }
remove_while_written v $pid
wait $pid
code=$?
cat v.log
[ $code -eq 3 ] || fail "vanished directory: exit code $code, expected 3 (124: a hang)"
[ "$(grep -c 'pbxshock: run failed' v.log)" -eq 1 ] || fail "vanished directory: expected one error line"
grep -qE "^pbxshock: run failed: cannot (create|write|rename) v/.*: No such file or directory" v.log ||
  fail "vanished directory: the message does not name the file"

# 4. A CSV series past a file-size limit (rank 0 writes it).
deck a.xml a 30 3 0.02 "" 40 32
( ulimit -f 150; mpi2 a.xml ) > a.log 2>&1
code=$?
[ $code -eq 3 ] || { cat a.log; fail "file-size limit: exit code $code, expected 3"; }
exactly_once a.log "pbxshock: run failed on rank 0: cannot write a/probe_line.csv: File too large"
echo "PASS"
