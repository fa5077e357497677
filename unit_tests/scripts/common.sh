# Shared by the robustness scripts (sourced): the arguments every script takes, a deck
# writer and a failure helper. Usage of a script: SCRIPT PBXSHOCK COMPARE WORK_DIR [MPIEXEC]
# with WORK_DIR under the build tree; the script empties it and writes only there.
set -u
PBX=$1
COMPARE=$2
WORK=$3
MPIEXEC=${4:-}
rm -rf "$WORK"
mkdir -p "$WORK"
cd "$WORK" || exit 1
# Open MPI's PMIx keeps its data store in shared-memory files, which a file-size limit stops
# (MPI_Init fails under ulimit -f); its hash store keeps them in memory.
export PMIX_MCA_gds=hash

fail() {
  echo "FAIL: $*"
  exit 1
}

# remove_while_written DIR PID: removes DIR, which the run PID is writing into. rm -rf can
# lose a race with the run: a file created while it empties the directory leaves the
# directory in place ("Directory not empty"), and the run goes on. Retry until it is gone.
remove_while_written() {
  for _ in $(seq 100); do
    rm -rf "$1" 2> /dev/null
    [ -e "$1" ] || return 0
    sleep 0.01
  done
  kill -9 "$2"
  fail "could not remove $1"
}

# deck FILE DIR STEPS CHECKPOINT_EVERY FIELD_INTERVAL RESTART_FROM PROBE_POINTS CELLS
# A periodic 2D Riemann problem of four quadrants: shocks cross patch and rank boundaries.
# PROBE_POINTS 0 writes no probe; RESTART_FROM "" starts afresh.
deck() {
  local probe=""
  if [ "$7" -gt 0 ]; then
    probe="<ParameterList name=\"Probes\"><ParameterList name=\"line\">
      <Parameter name=\"end_x\" type=\"double\" value=\"1\"/><Parameter name=\"end_y\" type=\"double\" value=\"1\"/>
      <Parameter name=\"points\" type=\"int\" value=\"$7\"/><Parameter name=\"every\" type=\"int\" value=\"1\"/>
    </ParameterList></ParameterList>"
  fi
  cat > "$1" <<XML
<ParameterList name="pbxshock">
  <ParameterList name="Time">
    <Parameter name="end_time" type="double" value="100"/>
    <Parameter name="max_steps" type="int" value="$3"/>
  </ParameterList>
  <ParameterList name="Mesh">
    <Parameter name="cells_x" type="int" value="$8"/>
    <Parameter name="cells_y" type="int" value="$8"/>
  </ParameterList>
  <ParameterList name="Boundary">
    <Parameter name="x_low" type="string" value="periodic"/>
    <Parameter name="x_high" type="string" value="periodic"/>
    <Parameter name="y_low" type="string" value="periodic"/>
    <Parameter name="y_high" type="string" value="periodic"/>
  </ParameterList>
  <ParameterList name="Initial Condition">
    <Parameter name="type" type="string" value="quadrants"/>
    <ParameterList name="Quadrants">
      <Parameter name="x_split" type="double" value="0.37"/>
      <Parameter name="y_split" type="double" value="0.61"/>
      <Parameter name="NE_density" type="double" value="1.5"/>
      <Parameter name="NE_pressure" type="double" value="1.5"/>
      <Parameter name="NE_velocity_x" type="double" value="0.3"/>
      <Parameter name="NW_density" type="double" value="0.5"/>
      <Parameter name="NW_pressure" type="double" value="0.3"/>
      <Parameter name="SW_density" type="double" value="0.2"/>
      <Parameter name="SW_pressure" type="double" value="0.1"/>
      <Parameter name="SE_density" type="double" value="1.0"/>
      <Parameter name="SE_pressure" type="double" value="2.0"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="directory" type="string" value="$2"/>
    <Parameter name="progress_every" type="int" value="100000"/>
    <Parameter name="checkpoint_every" type="int" value="$4"/>
    <Parameter name="field_interval" type="double" value="$5"/>
    <Parameter name="restart_from" type="string" value="$6"/>
  </ParameterList>
  $probe
</ParameterList>
XML
}
