#!/usr/bin/env bash
# Start-up with and without the class-data archive that ./kbh makes (same flags as ./kbh's ensure_archive).
# Run from anywhere after the jar is built: bench/startup/cds.sh > bench/startup/cds.txt (medians: sort the times per line).
cd "$(dirname "$0")/../.."
jsa="${TMPDIR:-/tmp}/kbh-startup.jsa"
rm -f $jsa
java -XX:ArchiveClassesAtExit=$jsa -Xlog:cds=off -Xlog:cds+dynamic=off -jar target/kbh.jar scenario hospital >/dev/null 2>&1
ls -la $jsa
echo "load at start: $(cut -d' ' -f1-3 /proc/loadavg)"; date -u
for cmd in "plan office --case 3" "scenario hospital"; do
  for i in 1 2 3 4 5 6 7; do
    for mode in without with; do
      if [ $mode = with ]; then f=(-XX:SharedArchiveFile=$jsa -Xlog:cds=off -Xlog:cds+dynamic=off); else f=(); fi
      /usr/bin/time -o "${TMPDIR:-/tmp}/kbh-startup.time" -f %e java "${f[@]}" -jar target/kbh.jar $cmd >/dev/null 2>&1; t=$(cat "${TMPDIR:-/tmp}/kbh-startup.time")
      echo "$cmd|$mode|$t"
    done
  done
done
echo "load at end: $(cut -d' ' -f1-3 /proc/loadavg)"; date -u
