#!/usr/bin/env bash
# Records docs/console-transcript.txt from a real terminal: the console runs in a detached tmux
# session (140 columns x 45 rows), keys are typed with `tmux send-keys`, the screen and its
# scroll-back are read with `tmux capture-pane -J` (wrapped lines joined). Run from the project:
#   docs/record-console-transcript.sh > docs/console-transcript.txt
set -euo pipefail
cd "$(dirname "$0")/.."
jar=target/kbh.jar
[ -f "$jar" ] || { echo "build the jar first (./kbh --help builds it)" >&2; exit 3; }
sock="kbh-transcript-$$"
t() { tmux -L "$sock" "$@"; }
typed() { t send-keys -l "$1"; t send-keys Enter; sleep "${2:-0.4}"; }
session() { # NAME COMMAND...
  t kill-server 2>/dev/null || true
  t -f /dev/null new-session -d -x 140 -y 45 "cd $PWD && $*; echo; echo \"(exit \$?)\"; sleep 600"
  t set-option -g history-limit 20000
  sleep 4
}
capture() { t capture-pane -p -J -S - | sed -e 's/[[:space:]]*$//' | grep -v '^$'; t kill-server; }

echo "KBH console: real sessions in a terminal (tmux, 140 columns by 45 rows; keys typed with tmux send-keys,"
echo "the screen and its scroll-back read with tmux capture-pane -J, blank lines removed), recorded on $(date -u +%F)"
echo "by docs/record-console-transcript.sh. --speed 10 runs the simulated world ten times faster than real"
echo "time. On the terminal the row just above the prompt shows the clock and what the robot does, e.g."
echo "\"[00:02:27] going to Doctors Room, 84 % (request 3)   (d01)\"; it is redrawn in place, so a capture"
echo "shows its last state only, above the last prompt."
echo
echo "=== Hospital, section 5.3.4 typed by hand ==="
echo "\$ java -jar target/kbh.jar console --speed 10"
session java -jar "$jar" console --speed 10
typed "request info p03 femaleWard maleWard"
typed "login Park"
typed 'request info p03 femaleWard "Male Ward"'
typed "request info p03 femalWard maleWard"
typed "login n01"
typed "request medicine p02 nursesroom 109"
typed "sched"
typed "start" 3
typed "login d01"
typed "request guide p03 doctorsRoom vipCabin" 1
typed "status"
typed "why"
typed "why 1"
typed "login p02"
typed "cancel 3"
typed "help request"
typed "quit" 1
typed "wait" 30
typed "status"
typed "quit" 3
capture

echo
echo "=== Office, section 5.2.4: case 3 typed by hand, a cancel, Stop Service, a second round ==="
echo "\$ java -jar target/kbh.jar console --world office --speed 10"
session java -jar "$jar" console --world office --speed 10
typed "help"
typed "login secretary"
typed "request Notes smith"
typed "request Notes ali urgent"
typed "request Mail kim urgent yes"
typed "request Fax lee confidential"
typed "request Fax park"
typed "request Mail lee confidential"
typed "request CD kim confidential"
typed "schedule"
typed "cancel 7"
typed "schedule"
typed "why"
typed "start" 2
typed "request Mail smith urgent"
typed "stop"
typed "status"
typed "release"
typed "wait" 40
typed "start" 1
typed "wait" 25
typed "status"
typed "quit" 3
capture
