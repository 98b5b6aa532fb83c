#!/usr/bin/env bash
# Tries examples/slurm/rhocop-bench.sbatch on a single-node Slurm cluster
# started here (Debian's slurm-wlm and munge; root): a bench's --list run
# as a job array, then collected. What it showed is in docs/benchmarks.md.
# Not part of the test command: it starts daemons and takes a minute.
#   bash scripts/try-slurm.sh [SUITE FLAGS...]   (default: --suite maps --quick)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
root=$PWD
if [[ $(id -u) -ne 0 ]]; then
  echo "try-slurm: run as root (it installs and starts slurmctld, slurmd and munged)" >&2
  exit 1
fi
bench=("$@")
((${#bench[@]} > 0)) || bench=(--suite maps --quick)

missing=()
for package in slurm-wlm munge; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
    missing+=("$package")
done
if ((${#missing[@]} > 0)); then
  apt-get update
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
fi
cmake --preset release >/dev/null
cmake --build --preset release --target rhocop_cli >/dev/null
rhocop=$root/build/apps/rhocop

work=$(mktemp -d /tmp/rhocop-slurm.XXXXXX)
host=$(hostname -s)
mkdir -p "$work/state" "$work/spool" /run/munge
chown munge:munge /run/munge
if ! pgrep -x munged >/dev/null; then
  runuser -u munge -- /usr/sbin/munged
fi
cat >"$work/slurm.conf" <<CONF
ClusterName=rhocop-try
SlurmctldHost=$host
SlurmUser=root
AuthType=auth/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=try Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$work/slurm.conf
stop() {
  [[ -f $work/slurmd.pid ]] && kill "$(cat "$work/slurmd.pid")" 2>/dev/null || true
  [[ -f $work/slurmctld.pid ]] && kill "$(cat "$work/slurmctld.pid")" 2>/dev/null || true
}
trap stop EXIT
/usr/sbin/slurmctld -f "$SLURM_CONF"
/usr/sbin/slurmd -f "$SLURM_CONF"
for _ in $(seq 60); do
  sinfo -h -o %T 2>/dev/null | grep -q idle && break
  sleep 1
done
sinfo

"$rhocop" bench "${bench[@]}" --threads 1 --out "$work/bench" --list >"$work/jobs.txt"
count=$(wc -l <"$work/jobs.txt")
echo "try-slurm: $count missions as a job array"
start=$(date +%s)
(cd "$work" && sbatch --wait --array="1-$count" "$root/examples/slurm/rhocop-bench.sbatch" jobs.txt)
echo "try-slurm: the array ran in $(($(date +%s) - start)) s"
"$rhocop" bench --collect "$work/bench" >/dev/null
"$rhocop" bench "${bench[@]}" --threads 1 --quiet --out "$work/one" >/dev/null
echo "try-slurm: collected summary against one process (timings differ):"
diff "$work/bench/summary.md" "$work/one/summary.md" || true
echo "try-slurm: everything is in $work"
