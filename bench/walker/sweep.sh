#!/usr/bin/env bash
# Sweeps the robot-and-visitor standoff of issue 15 (defect 4) over start offsets: for each
# offset T the hospital world (with its visitor) gets
#   at T request d01 guidePatient p02 doctorsRoom intensiveCareUnit
#   at T start
#   at T+1 request d01 guidePatient p01 receptionRoom doctorsRoom
# and the run counts as failed when the scenario exits non-zero (a request failed).
# Usage: bench/walker/sweep.sh [FIRST [LAST [JOBS]]]   (default 0 60 2); needs target/kbh.jar.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
first="${1:-0}"
last="${2:-60}"
jobs="${3:-2}"
jar="$here/target/kbh.jar"
[ -f "$jar" ] || { echo "sweep: $jar is missing; build it first (mvn -Dmaven.test.skip=true package)" >&2; exit 2; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

one() {
  local t="$1" f="$work/$1.scenario"
  cat >"$f" <<SCEN
scenario hospital
world $here/worlds/hospital.world
at $t request d01 guidePatient p02 doctorsRoom intensiveCareUnit
at $t start
at $((t + 1)) request d01 guidePatient p01 receptionRoom doctorsRoom
SCEN
  local rc=0
  java -jar "$jar" scenario --scenario "$f" >"$work/$t.out" 2>/dev/null || rc=$?
  local end
  end="$(grep -o 'simulated time [0-9:]*' "$work/$t.out" | tail -1 | cut -d' ' -f3)"
  if [ "$rc" -eq 0 ]; then
    echo "offset $t: ok, ended at ${end:-?}"
  else
    echo "offset $t: FAILED (exit $rc, ended at ${end:-?}): $(grep -m1 'failed (' "$work/$t.out" | sed 's/^ *//')"
  fi
}
export -f one
export here jar work

seq "$first" "$last" | xargs -P "$jobs" -I{} bash -c 'one {}' | sort -t' ' -k2,2n >"$work/all.txt"
cat "$work/all.txt"
total=$(wc -l <"$work/all.txt")
failed=$(grep -c FAILED "$work/all.txt" || true)
echo "$failed of $total offsets failed"
