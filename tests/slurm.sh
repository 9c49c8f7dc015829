#!/usr/bin/env bash
# A study on a real Slurm, as the README tells a cluster user to run one: Debian's
# slurm-wlm and munge (installed when missing) as a one-node cluster on localhost, all
# state in a private directory, every daemon stopped at the end. The README's own
# array script and submit lines (the blocks after <!-- slurm-script -->,
# <!-- slurm-submit --> and <!-- slurm-rerun -->), sized down to 4 seeds in 2 shards:
#   1. submit the array and the collect that depends on it; kill shard 2 as it starts;
#   2. the collect job must fail, naming shard 2's runs;
#   3. rerun shard 2 by the README's line, collect again by the README's line;
#   4. the collected tables must be byte-identical to an unsharded study's.
# Needs root (or sudo) for slurmd. About a minute.
set -euo pipefail
cd "$(dirname "$0")/.."
repo="$PWD"
babble="$repo/${CARGO_TARGET_DIR:-target}/release/babble"
[ -x "$babble" ] || { echo "tests/slurm.sh: build babble first (cargo build --release)" >&2; exit 1; }
fail() { echo "tests/slurm.sh: $*" >&2; exit 1; }

sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null || ! command -v munged >/dev/null; then
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends slurm-wlm munge >/dev/null
fi

tmp="$(mktemp -d)"
chmod 755 "$tmp"
cluster="$tmp/cluster"
mkdir -p "$cluster"/{munge,state,spool,log}
chmod 700 "$cluster/munge"

stop_cluster() {
  set +e
  if [ -f "$cluster/slurm.conf" ]; then
    SLURM_CONF="$cluster/slurm.conf" scancel --quiet --user="$(id -un)" 2>/dev/null
  fi
  for pid in "$cluster"/slurmd.pid "$cluster"/slurmctld.pid "$cluster"/munge/munged.pid; do
    [ -f "$pid" ] && $sudo kill "$(cat "$pid")" 2>/dev/null
  done
  for _ in $(seq 50); do
    alive=0
    for pid in "$cluster"/slurmd.pid "$cluster"/slurmctld.pid "$cluster"/munge/munged.pid; do
      [ -f "$pid" ] && kill -0 "$(cat "$pid")" 2>/dev/null && alive=1
    done
    [ $alive -eq 0 ] && break
    sleep 0.2
  done
  $sudo rm -rf "$tmp"
}
trap stop_cluster EXIT

# munge: its own key and socket, nothing of the system's.
dd if=/dev/urandom of="$cluster/munge/munge.key" bs=1 count=1024 status=none
chmod 400 "$cluster/munge/munge.key"
$sudo munged --force --socket="$cluster/munge/socket" --key-file="$cluster/munge/munge.key" \
  --pid-file="$cluster/munge/munged.pid" --log-file="$cluster/munge/munged.log" --seed-file="$cluster/munge/seed"

# Two free ports for slurmctld and slurmd.
read -r ctld_port d_port < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
host="$(hostname -s)"
cat >"$cluster/slurm.conf" <<EOF
ClusterName=babbletest
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$ctld_port
SlurmdPort=$d_port
AuthType=auth/munge
AuthInfo=socket=$cluster/munge/socket
CredType=cred/munge
StateSaveLocation=$cluster/state
SlurmdSpoolDir=$cluster/spool
SlurmctldPidFile=$cluster/slurmctld.pid
SlurmdPidFile=$cluster/slurmd.pid
SlurmctldLogFile=$cluster/log/slurmctld.log
SlurmdLogFile=$cluster/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
SwitchType=switch/none
ReturnToService=2
KillWait=5
MinJobAge=600
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$cluster/slurm.conf"
$sudo env SLURM_CONF="$SLURM_CONF" slurmctld -f "$SLURM_CONF"
$sudo env SLURM_CONF="$SLURM_CONF" slurmd -f "$SLURM_CONF"
for _ in $(seq 100); do
  [ "$(sinfo -h -o %T 2>/dev/null)" = "idle" ] && break
  sleep 0.2
done
[ "$(sinfo -h -o %T)" = "idle" ] || { tail -20 "$cluster"/log/*.log >&2; fail "the node did not come up"; }
echo "slurm: $(sinfo --version) on $host, ports $ctld_port/$d_port"

# The README's blocks, sized down: 4 seeds, 2 shards of 1 CPU, paths under $tmp.
block() {
  awk -v m="<!-- $1 -->" '$0 == m { on = 1; next } on && /^```sh/ { inside = 1; next } inside && /^```/ { exit } inside { print }' README.md
}
study="$tmp/study"
size_down() {
  sed -e "s#/shared/study-200#$study#g" -e "s#/shared/babble-venv/bin#$(dirname "$babble")#g" \
    -e 's#--seeds 1\.\.200#--seeds 1..4#' -e 's#--array=1-10#--array=1-2#' \
    -e 's#--cpus-per-task=4#--cpus-per-task=1#' -e 's#_ID/10"#_ID/2"#'
}
block slurm-script | size_down >"$tmp/study.sbatch"
block slurm-submit | size_down >"$tmp/submit.sh"
block slurm-rerun | size_down >"$tmp/rerun.sh"
grep -q -- '--shard "$SLURM_ARRAY_TASK_ID/2"' "$tmp/study.sbatch" || fail "the README's script no longer sizes down:
$(cat "$tmp/study.sbatch")"
grep -q 'sbatch --array=2 study.sbatch' "$tmp/rerun.sh" || fail "the README's rerun line changed: $(cat "$tmp/rerun.sh")"
cd "$tmp"

state() { scontrol show job "$1" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | head -1 | cut -d= -f2; }
wait_done() { # every job id given has left the queue
  for _ in $(seq 1500); do
    [ -z "$(squeue -h -j "$(IFS=,; echo "$*")" 2>/dev/null)" ] && return 0
    sleep 0.2
  done
  fail "jobs $* still queued after 5 min: $(squeue)"
}

# 1. Submit as the README says; kill shard 2 as soon as it runs.
array="$(bash -c 'set -e; source ./submit.sh >/dev/null; echo "$array"')"
collect="$(squeue -h -o '%i %E' | awk '/afterany/ { print $1 }')"
[ -n "$array" ] && [ -n "$collect" ] || fail "submit did not queue an array and a collect: $(squeue)"
for _ in $(seq 300); do
  [ "$(state "${array}_2")" = "RUNNING" ] && break
  sleep 0.1
done
[ "$(state "${array}_2")" = "RUNNING" ] || fail "shard 2 never ran: $(squeue)"
scancel "${array}_2"
wait_done "$array" "$collect"

# 2. The collect job fails and names shard 2's runs (seeds 2 and 4).
[ "$(state "${array}_1")" = "COMPLETED" ] || fail "shard 1 ended $(state "${array}_1"): $(cat "$study"/slurm/*_1.out)"
[ "$(state "$collect")" = "FAILED" ] || fail "the collect of an incomplete study ended $(state "$collect")"
log="$study/slurm/collect-$collect.out"
grep -q "2 of 4 planned runs are missing" "$log" && grep -q "base/2" "$log" && grep -q "base/4" "$log" ||
  fail "the collect's log does not name the missing runs: $(cat "$log")"
[ ! -e "$study/study.parquet" ] || fail "an incomplete collect wrote study.parquet"
grep -q "study: \[2/2\] base/3 ran" "$study/slurm/${array}_1.out" ||
  fail "shard 1's log has no line per run: $(cat "$study/slurm/${array}_1.out")"
echo "killed shard 2; the collect failed naming base/2 and base/4"

# 3. Rerun shard 2 the README's way, then the collect again.
rerun="$(bash rerun.sh | awk '/Submitted batch job/ { print $4 }')"
[ -n "$rerun" ] || fail "the rerun queued nothing"
wait_done "$rerun"
[ "$(state "$rerun")" = "COMPLETED" ] || fail "the rerun of shard 2 ended $(state "$rerun"): $(cat "$study"/slurm/"$rerun"*.out)"
grep -A2 -- '--wrap' submit.sh | grep -o '"[^"]*--collect[^"]*"' | tr -d '"' >collect.cmd
[ -s collect.cmd ] || fail "no collect line in the README's submit block"
again="$(sbatch --parsable --output="$study/slurm/collect-%j.out" --wrap "$(cat collect.cmd)")"
wait_done "$again"
[ "$(state "$again")" = "COMPLETED" ] || fail "the collect after the rerun ended $(state "$again"): $(cat "$study/slurm/collect-$again.out")"

# 4. The same tables as an unsharded study of the same runs.
"$babble" study paper --seeds 1..4 --out "$tmp/whole" --keep tables --quiet
for t in study.parquet study_goals.parquet study_fits.parquet study.md study.json; do
  cmp "$study/$t" "$tmp/whole/$t" || fail "$t differs between the Slurm study and the unsharded one"
done
find "$study/runs" -name '*.mcap' | grep -q . && fail "--keep tables left arm logs"
echo "slurm: 2 shards (one killed and rerun by the README's line) collected byte-identical to the unsharded study"
