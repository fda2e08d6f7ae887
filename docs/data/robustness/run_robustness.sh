#!/usr/bin/env bash
# The robustness curves of docs/turbulence.md: infotaxis, space-aware infotaxis and
# counterturning on the windy benchmark (the published medium-detections setting) when
# the posterior's D, V or R is the world's times 0.25, 0.5, 1, 2 or 4; the world keeps the
# true values (--model-d-factor, --model-v-factor, --model-r-factor). The same episodes
# (seed 1, episodes 0..N-1) at every point.
#
# Counterturning keeps no posterior: its only model quantity is the plume's width,
# c sqrt(D y / V), so a wrong D or V is counterturning with c = 2 sqrt(fD / fV), and R does
# not enter it (its R curve is its factor-1 point at every factor).
#
# WORLD filament runs the same study on the filament plume (docs/turbulence.md), the
# searcher 1.5 m downwind of the source, the posterior on the windy formula
# (--formula windy) whose D, V and R default to the world's own (eval/windy_formula.hpp)
# and are multiplied by the same factors; counterturning there reads the world's declared
# transport, so its width is set by c as on the windy benchmark.
#
# Usage: docs/data/robustness/run_robustness.sh BUILD_DIR OUT_DIR EPISODES [MAX_STEPS] [WORLD]
# (WORLD windy, the default, or filament)
# then docs/plots/robustness.py OUT_DIR docs/figures/robustness.png
set -euo pipefail
bin="$1/cli/olfsearch"
out="$2"
n="$3"
max_steps="${4:-2000}"
world="${5:-windy}"
mkdir -p "$out"
case "$world" in
  windy) common=(--model windy) ;;
  filament) common=(--model filament --formula windy --downwind 1.5) ;;
  *) echo "run_robustness.sh: WORLD is windy or filament, got '$world'" >&2; exit 2 ;;
esac
common+=(--max-steps "$max_steps" --threads 2 --seed 1 --episodes "$n" --rollouts 0)
# A run already made with the same arguments (factor 1 of D, V and R; counterturning's
# equal widths) is the same run, episode for episode: its report is copied.
declare -A made
run_once() {
  local json="$1"
  shift
  local key="$*"
  if [ ! -f "$json" ]; then
    if [ -n "${made[$key]:-}" ]; then
      cp "${made[$key]}" "$json"
    else
      nice -n 10 "$@" --json "$json" > /dev/null
    fi
  fi
  made[$key]="$json"
}
for kind in d v r; do
  for f in 0.25 0.5 1 2 4; do
    factor=()
    [ "$f" = 1 ] || factor=("--model-${kind}-factor" "$f")
    run_once "$out/${kind}_${f}.json" "$bin" compare "${common[@]}" --policies infotaxis,space-aware-infotaxis "${factor[@]}"
    c=$(python3 -c "import math; k='$kind'; f=$f; print(2 * math.sqrt(f if k == 'd' else 1 / f if k == 'v' else 1))")
    run_once "$out/${kind}_${f}_counterturning.json" "$bin" evaluate "${common[@]}" --policy "counterturning:c=$c"
  done
done
