#!/usr/bin/env bash
# Runs the README's Slurm recipes on a throw-away one-node Slurm cluster on this machine and
# checks that sharding changes nothing: the merged sweep CSV and the merged suite JUnit must
# equal an unsharded run's (timing fields removed).
#
#   scripts/test-slurm.sh        (as root, or with sudo; after scripts/build.sh)
#
# It installs slurm-wlm and munge when missing (without letting apt start their services),
# writes a slurm.conf with localhost ports into a temporary directory, starts munged,
# slurmctld and slurmd from there in the foreground of background jobs, and stops every
# daemon it started, by pid, however it ends (trap). Nothing is left running or installed as a
# service. Sized for a 2-core machine: a 4-shard job array of a 4-variant sweep with a
# dependent (afterany) merge, and a 3-shard array of a 3-scenario suite with a merge; a few
# minutes in all.
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
bench=$repo/build/app/rh1bench
[ -x "$bench" ] || { echo "test-slurm: $bench missing: run scripts/build.sh first" >&2; exit 2; }

sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)

# --- packages (idempotent) ------------------------------------------------------------
missing=()
for p in slurm-wlm munge; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  # a policy that forbids service starts while apt runs, so that no system munged/slurmd is
  # left running (containers usually have one already; then it is left as it is)
  policy=/usr/sbin/policy-rc.d
  made_policy=0
  if [ ! -e "$policy" ]; then
    printf '#!/bin/sh\nexit 101\n' | "${sudo_cmd[@]}" tee "$policy" >/dev/null
    "${sudo_cmd[@]}" chmod 755 "$policy"
    made_policy=1
  fi
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" || { [ "$made_policy" -eq 0 ] || "${sudo_cmd[@]}" rm -f "$policy"; exit 1; }
  [ "$made_policy" -eq 0 ] || "${sudo_cmd[@]}" rm -f "$policy"
  # under systemd the packages enable their units for the next boot: we installed them only
  # for this test, so they stay off
  if [ -d /run/systemd/system ] && command -v systemctl >/dev/null; then
    "${sudo_cmd[@]}" systemctl disable --now munge slurmd slurmctld >/dev/null 2>&1 || true
  fi
fi

# --- a private cluster ------------------------------------------------------------------
tmp=$(mktemp -d /tmp/rh1bench-slurm.XXXXXX)
chmod 700 "$tmp"
pids=()  # daemons we started, stopped in reverse order
cleanup() {
  local code=$?
  set +e
  if [ -n "${SLURM_CONF:-}" ] && [ ${#pids[@]} -gt 0 ]; then
    scancel --quiet --user="$(id -un)" 2>/dev/null  # our jobs only: the cluster is ours
  fi
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do
    kill -TERM "${pids[i]}" 2>/dev/null
  done
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do
    for _ in $(seq 50); do kill -0 "${pids[i]}" 2>/dev/null || break; sleep 0.2; done
    kill -KILL "${pids[i]}" 2>/dev/null
    wait "${pids[i]}" 2>/dev/null
  done
  # job steps daemonize (slurmstepd): stop any still running from our spool, by pid
  for f in /proc/[0-9]*/cmdline; do
    pid=${f#/proc/}; pid=${pid%/cmdline}
    # a process may end between the glob and the read: the braces keep the shell's own
    # "No such file" for the redirection quiet too
    if { tr '\0' ' ' <"$f"; } 2>/dev/null | grep -q "^slurmstepd"; then
      if { tr '\0' '\n' <"/proc/$pid/environ"; } 2>/dev/null | grep -qx "SLURM_CONF=$tmp/slurm.conf"; then
        kill -KILL "$pid" 2>/dev/null
      fi
    fi
  done
  if [ "$code" -ne 0 ]; then
    echo "test-slurm: FAILED (exit $code); daemon logs:" >&2
    tail -n 20 "$tmp"/*.log >&2 2>/dev/null
  fi
  rm -rf "$tmp"
  exit "$code"
}
trap cleanup EXIT
trap 'exit 130' INT TERM HUP

host=$(hostname -s)
cpus=$(nproc)
# ports from the pid, in a range nothing standard uses, so two runs do not collide
base=$((20000 + ($$ % 2000) * 4))
mkdir -p "$tmp"/{state,spool,munge}
chmod 700 "$tmp"/munge

# munge: its own key and socket, nothing shared with a system munged
mungekey --create --keyfile="$tmp/munge/munge.key" --force
chmod 400 "$tmp/munge/munge.key"
munged --foreground --force --key-file="$tmp/munge/munge.key" \
  --socket="$tmp/munge/munge.socket" --pid-file="$tmp/munge/munged.pid" \
  --seed-file="$tmp/munge/munge.seed" --log-file="$tmp/munged.log" >>"$tmp/munged.log" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [ -S "$tmp/munge/munge.socket" ] && break; sleep 0.1; done
[ -S "$tmp/munge/munge.socket" ] || { echo "test-slurm: munged did not start" >&2; exit 1; }

cat >"$tmp/slurm.conf" <<EOF
ClusterName=rh1test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$base
SlurmdPort=$((base + 1))
SlurmUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/munge/munge.socket
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
KillWait=5
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$tmp/slurm.conf

# in the foreground of background jobs, so that $! is the daemon's own pid
slurmctld -D -i -f "$SLURM_CONF" >>"$tmp/slurmctld.out.log" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$host" >>"$tmp/slurmd.out.log" 2>&1 &
pids+=($!)
for _ in $(seq 100); do
  state=$(sinfo -h -n "$host" -o %t 2>/dev/null || true)
  [ "$state" = "idle" ] && break
  sleep 0.3
done
[ "$state" = "idle" ] || { echo "test-slurm: the node did not come up (state '$state')" >&2; exit 1; }
echo "test-slurm: one-node cluster up ($host, $cpus CPUs, ports $base-$((base + 1)))"

# waits for a job (and an array's tasks) to leave the queue
wait_job() {
  local jid=$1 limit=$2 t=0
  while squeue -h -j "$jid" 2>/dev/null | grep -q .; do
    sleep 2
    t=$((t + 2))
    [ "$t" -lt "$limit" ] || { echo "test-slurm: job $jid still queued after ${limit}s" >&2; squeue >&2; return 1; }
  done
}

# the recipes run in a work directory that looks like the repository's top (build/, scripts/
# and scenarios/ linked or copied), so the README's relative paths work and nothing is
# written into the repository
work=$tmp/work
mkdir -p "$work"
ln -s "$repo/build" "$work/build"
ln -s "$repo/scripts" "$work/scripts"
cd "$work"

# --- the sweep: a job array of 4 shards, merged by a dependent job ---------------------------
# the README's sbatch file, fitted to 2 cores: 4 shards of one CPU (the node runs 2 at once)
# over a 2 x 2 grid of walk_slow
mkdir -p logs sweep
sweep_params=(--param gait.step_time=0.8,0.9 --param walk.step.lx=0.06,0.08)
cat >sweep.sbatch <<EOF
#!/bin/bash
#SBATCH --job-name=rh1-sweep
#SBATCH --array=1-4
#SBATCH --cpus-per-task=1
#SBATCH --time=00:10:00
#SBATCH --output=logs/%A_%a.out
build/app/rh1bench sweep $repo/scenarios/walk_slow.xml \\
  ${sweep_params[*]} \\
  --shard "\${SLURM_ARRAY_TASK_ID}/\${SLURM_ARRAY_TASK_COUNT}" -j "\${SLURM_CPUS_PER_TASK}" \\
  --csv "sweep/part-\${SLURM_ARRAY_TASK_ID}.csv"
EOF
start=$SECONDS
jid=$(sbatch --parsable sweep.sbatch)
merge=$(sbatch --parsable --dependency=afterany:$jid --output=logs/merge-sweep.out --wrap \
  'build/app/rh1bench merge --csv sweep.csv sweep/part-*.csv && scripts/plot_sweep.py sweep.csv --out plots')
echo "test-slurm: sweep array $jid (4 shards), merge $merge (afterany)"

# one thing at a time on 2 cores: the unsharded reference runs after the merge
wait_job "$jid" 300
wait_job "$merge" 120
cat logs/merge-sweep.out
[ -s sweep.csv ] || { echo "test-slurm: no merged sweep.csv" >&2; cat logs/*.out >&2; exit 1; }
ls plots/* >/dev/null
echo "test-slurm: sweep sharded and merged in $((SECONDS - start)) s"
build/app/rh1bench sweep "$repo/scenarios/walk_slow.xml" "${sweep_params[@]}" -j "$cpus" \
  --csv sweep-unsharded.csv >/dev/null

# --- the suite: a job array of 3 shards of 3 short scenarios, then a merge --------------------
mkdir -p scenarios
cp "$repo/scenarios/stand.xml" "$repo/scenarios/expected_fail/stand_torque_too_strict.xml" \
  "$repo/scenarios/expected_fail/stand_push_over.xml" scenarios/
start=$SECONDS
jid=$(sbatch --parsable --array=1-3 --cpus-per-task=1 --output=logs/suite_%A_%a.out --wrap \
  'build/app/rh1bench suite scenarios --shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT --junit junit-$SLURM_ARRAY_TASK_ID.xml --out results-$SLURM_ARRAY_TASK_ID')
merge=$(sbatch --parsable --dependency=afterany:$jid --output=logs/merge-suite.out --wrap \
  'build/app/rh1bench merge --junit junit.xml --out results junit-*.xml results-*/')
echo "test-slurm: suite array $jid (3 shards), merge $merge (afterany)"
wait_job "$jid" 300
wait_job "$merge" 120
cat logs/merge-suite.out
[ -s junit.xml ] || { echo "test-slurm: no merged junit.xml" >&2; cat logs/*.out >&2; exit 1; }
echo "test-slurm: suite sharded and merged in $((SECONDS - start)) s"
build/app/rh1bench suite scenarios -j "$cpus" --junit junit-unsharded.xml \
  --out results-unsharded >/dev/null || true  # an exit code of 0/1 is the verdict, compared below

# --- sharded == unsharded, timing aside ---------------------------------------------------------
/usr/bin/python3 - sweep.csv sweep-unsharded.csv junit.xml junit-unsharded.xml results results-unsharded <<'EOF'
import csv, json, os, re, sys
import xml.etree.ElementTree as ET

TIMING = {"wall_time", "realtime_factor", "time", "timestamp"}

def table(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return sorted(({k: v for k, v in r.items() if k not in TIMING} for r in rows),
                  key=lambda r: json.dumps(r, sort_keys=True))

def tree(path):
    def walk(e):
        attrs = {k: v for k, v in e.attrib.items() if k not in TIMING}
        text = re.sub(r"real-time factor \S+", "real-time factor -", (e.text or "").strip())
        return (e.tag, sorted(attrs.items()), text, sorted(walk(c) for c in e))
    return walk(ET.parse(path).getroot())

def reports(d):
    out = {}
    for name in sorted(os.listdir(d)):
        if name.endswith(".json"):
            with open(os.path.join(d, name)) as f:
                r = json.load(f)
            for k in TIMING:
                r.get("metrics", {}).pop(k, None)
            out[name] = r
    return out

sweep, sweep1, junit, junit1, res, res1 = sys.argv[1:]
ok = True
for what, a, b in (("sweep CSV", table(sweep), table(sweep1)),
                   ("suite JUnit", tree(junit), tree(junit1)),
                   ("suite reports", reports(res), reports(res1))):
    same = a == b
    ok &= same
    print(f"test-slurm: merged {what}: {'same as' if same else 'DIFFERENT from'} the unsharded run")
if len(table(sweep)) != 4:
    print("test-slurm: the merged sweep does not have 4 rows")
    ok = False
if len(ET.parse(junit).getroot().findall(".//testcase")) != 3:
    print("test-slurm: the merged JUnit does not have 3 testcases")
    ok = False
sys.exit(0 if ok else 1)
EOF
echo "test-slurm: ok"
