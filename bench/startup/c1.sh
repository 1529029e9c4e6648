#!/usr/bin/env bash
# One-shot commands with the class-data archive alone and with the archive and C1 alone (-XX:TieredStopAtLevel=1,
# as ./kbh starts them), beside `java -version`, interleaved. Run after ./kbh has built the jar and its archive:
# bench/startup/c1.sh > bench/startup/c1.txt (columns: java -version, plan archive, plan archive+C1,
# scenario archive, scenario archive+C1; take the median of each column).
cd "$(dirname "$0")/../.."
[ -f target/kbh.jsa ] || { echo "no target/kbh.jsa: run ./kbh plan office --case 3 once first" >&2; exit 2; }
A=(-XX:SharedArchiveFile=target/kbh.jsa -Xlog:cds=off -Xlog:cds+dynamic=off)
out="${TMPDIR:-/tmp}/kbh-c1.time"
t() { /usr/bin/time -o "$out" -f %e "$@" >/dev/null 2>&1; cat "$out"; }
echo "load at start: $(cut -d' ' -f1-3 /proc/loadavg)"; date -u
for i in $(seq 1 10); do
  echo "$(t java -version) $(t java "${A[@]}" -jar target/kbh.jar plan office --case 3)" \
    "$(t java "${A[@]}" -XX:TieredStopAtLevel=1 -jar target/kbh.jar plan office --case 3)" \
    "$(t java "${A[@]}" -jar target/kbh.jar scenario hospital)" \
    "$(t java "${A[@]}" -XX:TieredStopAtLevel=1 -jar target/kbh.jar scenario hospital)"
done
echo "load at end: $(cut -d' ' -f1-3 /proc/loadavg)"; date -u
