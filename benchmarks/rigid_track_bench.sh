#!/usr/bin/env bash
# Wall time of the rigid-track runs of the speed targets (docs/performance.md, "Rigid track"),
# an old and a new `ferro` interleaved in one run of this script so that both see the same load:
# the Alfa Pendular demonstration on rigid track (18 s simulated; target ≥ 20× faster than real
# time) and `ferro critical-speed` of Manchester vehicle 1 on rigid track (target < 60 s). Each
# case is repeated REPS times, old and new alternating; the median is printed. The results of the
# last repetition of each binary are compared (critical_speed.csv identical; the Alfa run's
# wheelset and wheel histories by benchmarks/compare_runs.py).
# Usage: bash benchmarks/rigid_track_bench.sh OLD_FERRO NEW_FERRO [REPS] [cases...]
#   cases: alfa, critical (default: both). CRITICAL_SET="--set critical_speed.to_kmh=200 …"
#   narrows the search (the full one spends most of its time in flange contact at high speed,
#   docs/performance.md).
set -euo pipefail
cd "$(dirname "$0")/.."
old=$(realpath "$1")
new=$(realpath "$2")
reps=${3:-3}
shift $(( $# < 3 ? $# : 3 ))
cases=${*:-alfa critical}
work=$(mktemp -d)
echo "machine: $(nproc) cores, $(free -g | awk '/Mem:/{print $2}') GiB,$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2); $(date -u '+%F %H:%M UTC'), load $(cut -d' ' -f1-3 /proc/loadavg)"
median() { sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : 0.5 * (a[NR / 2] + a[NR / 2 + 1])}'; }
timed() {  # timed LABEL CMD... : appends the wall time to $work/LABEL.times
  local label=$1
  shift
  local start end
  start=$(date +%s.%N)
  /usr/bin/time -f "%U %S" -o "$work/$label.cpu1" "$@" > "$work/$label.log" 2>&1
  end=$(date +%s.%N)
  awk "BEGIN {print $end - $start}" >> "$work/$label.times"
  awk '{print $1 + $2}' "$work/$label.cpu1" >> "$work/$label.cpu"
}
for case in $cases; do
  for ((r = 0; r < reps; ++r)); do
    for which in old new; do
      bin=${!which}
      rm -rf "$work/$case-$which"
      case $case in
        alfa) timed "$case-$which" "$bin" run examples/alfa-pendular/run.yaml --track rigid --out "$work/$case-$which" \
                --no-plots --quiet ;;
        critical) timed "$case-$which" "$bin" critical-speed examples/manchester-vehicle1/run.yaml --track rigid \
                    --out "$work/$case-$which" --no-plots --quiet ${CRITICAL_SET:-} ;;
      esac
    done
  done
  t_old=$(median < "$work/$case-old.times")
  t_new=$(median < "$work/$case-new.times")
  c_old=$(median < "$work/$case-old.cpu")
  c_new=$(median < "$work/$case-new.cpu")
  printf "%-9s wall: old %7.2f s  new %7.2f s  (median of %d; old/new %.2f)  old: %s  new: %s\n" "$case" "$t_old" \
    "$t_new" "$reps" "$(awk "BEGIN {print $t_old / $t_new}")" "$(tr '\n' ' ' < "$work/$case-old.times")" \
    "$(tr '\n' ' ' < "$work/$case-new.times")"
  printf "%-9s CPU (user + sys, all threads): old %7.2f s  new %7.2f s  (old/new %.2f)\n" "$case" "$c_old" "$c_new" \
    "$(awk "BEGIN {print $c_old / $c_new}")"
  case $case in
    alfa) /usr/bin/python3 benchmarks/compare_runs.py "$work/alfa-old/rigid" "$work/alfa-new/rigid" ;;
    critical) # The speeds run, in order, and their verdicts; the decay rates side by side.
              if cmp -s <(cut -d, -f1-3 "$work/critical-old/critical_speed.csv") \
                        <(cut -d, -f1-3 "$work/critical-new/critical_speed.csv"); then
                echo "critical: the same runs in the same order with the same verdicts"
              else
                echo "critical: the runs or verdicts DIFFER"
              fi
              paste -d, <(cut -d, -f1,3,4 "$work/critical-old/critical_speed.csv") \
                        <(cut -d, -f3,4 "$work/critical-new/critical_speed.csv") ;;
  esac
done
rm -rf "$work"
