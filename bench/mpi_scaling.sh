#!/usr/bin/env bash
# The wall time of a whole `olfsearch evaluate` command, 2 MPI ranks against 1 process with
# the same threads budget, with each process's CPU time and the machine's load beside it.
#
#   bench/mpi_scaling.sh [OLFSEARCH] [EPISODES] [REPEATS]
#
# Defaults: build/cli/olfsearch, 10^6 episodes, 3 repeats. Each configuration is run
# REPEATS times, interleaved (so that a change of load hits every configuration alike),
# and the minimum wall time is reported with the load average (`uptime`) read just before
# that run. The configurations, all `evaluate --policy cone --start 0,100 --seed 1` with
# --json and --csv written (to a scratch directory):
#
#   1x1   one process, 1 thread          2x1   mpirun -n 2, 1 thread per rank
#   1x2   one process, 2 threads         (2x1 against 1x2: the same 2 threads; against 1x1: 1 per process)
#
# "wall" is the whole command from launch to exit (mpirun's start-up included); "eval" the
# evaluation's own wall_seconds from the JSON; CPU is user + system of each process
# (/usr/bin/time), rank by rank under mpirun. The records of every run are compared with
# those of the first: the script fails if any differs.
set -euo pipefail

binary=${1:-build/cli/olfsearch}
episodes=${2:-1000000}
repeats=${3:-3}
mpirun_bin=${MPIRUN:-mpirun}
# Extra mpirun flags, e.g. MPIRUN_FLAGS="--bind-to none" on a machine shared with other work
# (Open MPI binds each of 2 ranks to a core by default).
read -r -a mpirun_flags <<< "${MPIRUN_FLAGS:-}"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_btl_vader_single_copy_mechanism=none

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
args=(evaluate --policy cone --start 0,100 --episodes "$episodes" --seed 1)

# run NAME REPEAT: one measurement; prints "NAME wall eval load cpu-per-process".
run() {
  local name=$1 repeat=$2 load start end
  local out=$scratch/$name.$repeat
  load=$(uptime | sed 's/.*load average: //; s/,.*//')
  local timing=(/usr/bin/time -f "%U %S" -o)
  start=$(date +%s.%N)
  case $name in
    1x1) "${timing[@]}" "$out.time.0" "$binary" "${args[@]}" --threads 1 --json "$out.json" --csv "$out.csv" >/dev/null ;;
    1x2) "${timing[@]}" "$out.time.0" "$binary" "${args[@]}" --threads 2 --json "$out.json" --csv "$out.csv" >/dev/null ;;
    2x1) "$mpirun_bin" -n 2 --oversubscribe "${mpirun_flags[@]}" sh -c \
           'exec /usr/bin/time -f "%U %S" -o "$0.time.$OMPI_COMM_WORLD_RANK" "$@"' \
           "$out" "$binary" "${args[@]}" --threads 1 --json "$out.json" --csv "$out.csv" >/dev/null ;;
  esac
  end=$(date +%s.%N)
  local cpu=""
  for f in "$out".time.*; do
    cpu+=$(awk '{printf "%.2f+%.2f ", $1, $2}' "$f")
  done
  local eval_seconds
  eval_seconds=$(python3 -c "import json,sys; d = json.load(open(sys.argv[1])); print('%.2f' % d['results'][0]['wall_seconds'])" "$out.json")
  if [[ -n ${reference:-} ]]; then
    cmp -s "$reference" "$out.csv" || { echo "records of $name differ from the first run's" >&2; exit 1; }
  else
    reference=$out.csv
  fi
  printf '%s %.2f %s %s %s\n' "$name" "$(awk -v a="$start" -v b="$end" 'BEGIN {print b - a}')" "$eval_seconds" "$load" "$cpu"
}

echo "# $episodes cone episodes from (0, 100), $repeats repeats, $(nproc) cores; $(date -u +%FT%TZ)"
echo "# config wall_s eval_s load1 cpu_user+sys_per_process"
for repeat in $(seq "$repeats"); do
  for name in 1x1 1x2 2x1; do run "$name" "$repeat"; done
done | tee "$scratch/all"
echo "# minimum wall time of each (with its run's load and CPU):"
for name in 1x1 1x2 2x1; do
  grep "^$name " "$scratch/all" | sort -k2,2g | head -1
done | tee "$scratch/min"
awk '{wall[$1]=$2} END {printf "# ratios of the whole command: 1x1 / 2x1 = %.2f, 1x2 / 2x1 = %.2f\n", wall["1x1"]/wall["2x1"], wall["1x2"]/wall["2x1"]}' "$scratch/min"
