#!/usr/bin/env bash
# One-shot commands with the class-data archive alone and with the archive and C1 alone (-XX:TieredStopAtLevel=1,
# as ./kbh starts them), beside `java -version`, interleaved. Run after ./kbh has built the jar and its archive:
# bench/startup/c1.sh > bench/startup/c1.txt (columns, in milliseconds of wall time: java -version, plan archive,
# plan archive+C1, scenario archive, scenario archive+C1; the last line gives each column's median).
cd "$(dirname "$0")/../.."
[ -f target/kbh.jsa ] || { echo "no target/kbh.jsa: run ./kbh plan office --case 3 once first" >&2; exit 2; }
A=(-XX:SharedArchiveFile=target/kbh.jsa -Xlog:cds=off -Xlog:cds+dynamic=off)
# Milliseconds from the shell's clock: /usr/bin/time's %e has 10 ms steps, an eighth of `java -version`.
t() { local s; s=$(date +%s%N); "$@" >/dev/null 2>&1; echo $(( ($(date +%s%N) - s) / 1000000 )); }
rows=()
echo "load at start: $(cut -d' ' -f1-3 /proc/loadavg)"; date -u
for i in $(seq 1 10); do
  row="$(t java -version) $(t java "${A[@]}" -jar target/kbh.jar plan office --case 3)"
  row+=" $(t java "${A[@]}" -XX:TieredStopAtLevel=1 -jar target/kbh.jar plan office --case 3)"
  row+=" $(t java "${A[@]}" -jar target/kbh.jar scenario hospital)"
  row+=" $(t java "${A[@]}" -XX:TieredStopAtLevel=1 -jar target/kbh.jar scenario hospital)"
  echo "$row"; rows+=("$row")
done
median() { sort -n | awk '{a[NR] = $1} END {print (NR % 2 ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2)}'; }
echo "medians: $(for c in 1 2 3 4 5; do printf '%s\n' "${rows[@]}" | awk -v c=$c '{print $c}' | median; done | tr '\n' ' ')"
echo "load at end: $(cut -d' ' -f1-3 /proc/loadavg)"; date -u
