#!/bin/bash
# usage: ab.sh ROUNDS N P O  -> lines: variant wall on-cpu
cd /work/wt-jpl
R=$1; N=$2; P=$3; O=$4
TC=/lib/x86_64-linux-gnu/libtcmalloc_minimal.so.4
CP=target/kbh.jar:/tmp/jplw/cls
ext() { grep "loop per run" | sed -E 's/.*wall ([0-9.]+) ms, on-cpu ([0-9.]+) ms, runqueue wait ([0-9.]+).*/\1 \2 \3/'; }
for r in $(seq $R); do
  l=$(cut -d' ' -f1 /proc/loadavg)
  echo "jpl $l $(java -cp $CP JplProbe $P $O $N 2>&1 | ext)"
  echo "jpl+tc $l $(LD_PRELOAD=$TC java -cp $CP JplProbe $P $O $N 2>&1 | ext)"
  echo "swipl $l $(swipl /tmp/jplw/Main.pl src/main/prolog/office /tmp/jplw/kb-$P-$O.P $N 2>&1 | ext)"
done
