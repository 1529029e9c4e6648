#!/usr/bin/env bash
# Kills kbh serve with SIGKILL while a nurse posts requests, starts it again on the same data folder,
# and at the end checks that every request that got a 201 is in the server's list exactly once:
# no acknowledged request lost or duplicated (SECURITY.md, "Nothing accepted is lost").
# Usage: bench/server/kill-restart.sh [KILLS [PORT]]   (default 10 18479); needs target/kbh.jar, curl.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
kills="${1:-10}"
port="${2:-18479}"
jar="$here/target/kbh.jar"
[ -f "$jar" ] || { echo "kill-restart: $jar is missing; build it first (mvn -Dmaven.test.skip=true package)" >&2; exit 2; }
work="$(mktemp -d)"
pid=""
trap '[ -n "$pid" ] && kill -9 "$pid" 2>/dev/null; rm -rf "$work"' EXIT
url="http://127.0.0.1:$port"
json=(-H 'Content-Type: application/json')

start() {
  java -jar "$jar" serve --data "$work/data" --port "$port" --speed 20 >"$work/serve.out" 2>&1 &
  pid=$!
  for _ in $(seq 1 300); do
    curl -s "$url/api/health" >/dev/null 2>&1 && return 0
    sleep 0.1
  done
  echo "kill-restart: the server did not start: $(cat "$work/serve.out")" >&2
  exit 1
}

token() { # user secret
  curl -s "${json[@]}" -d "{\"user\":\"$1\",\"secret\":\"$2\"}" "$url/api/login" | sed -n 's/.*"token":"\([^"]*\)".*/\1/p'
}

start
secret=$(sed -n 's/.*one-time secret \([^ ]*\).*/\1/p' "$work/serve.out" | head -1)
manager=$(token manager "$secret")
curl -s "${json[@]}" -H "Authorization: Bearer $manager" -d '{"user":"n01","secret":"ward-nurse-secret-1"}' \
  "$url/api/users" >/dev/null
: >"$work/accepted"
places=(nursesRoom femaleWard maleWard doctorsRoom vipCabin drugStore)
patients=(p01 p02 p03 p04 p05)
n=0
for k in $(seq 1 "$kills"); do
  nurse=$(token n01 ward-nurse-secret-1)
  # Post until the kill, which comes at a moment of its own (0.3 to 2.2 s after the posts begin).
  (
    while true; do
      n=$((n + 1))
      from=${places[$((RANDOM % 6))]}; to=${places[$((RANDOM % 6))]}
      [ "$from" = "$to" ] && continue
      body="{\"service\":\"deliverMedicine\",\"for\":\"${patients[$((RANDOM % 5))]}\",\"from\":\"$from\",\"to\":\"$to\"}"
      out=$(curl -s -m 5 -w '\n%{http_code}' "${json[@]}" -H "Authorization: Bearer $nurse" -d "$body" \
        "$url/api/requests" 2>/dev/null) || break
      code=${out##*$'\n'}
      if [ "$code" = 201 ]; then
        echo "$out" | head -1 | sed -n 's/.*"id":\([0-9]*\).*/\1/p' >>"$work/accepted"
      fi
    done
  ) &
  poster=$!
  sleep "0.$((RANDOM % 20 + 3))"
  kill -9 "$pid"; wait "$pid" 2>/dev/null || true
  wait "$poster" 2>/dev/null || true
  start
done
manager=$(token manager "$secret")
curl -s -H "Authorization: Bearer $manager" "$url/api/requests" | tr '{' '\n' | sed -n 's/^"id":\([0-9]*\),.*/\1/p' \
  | sort -n >"$work/listed"
sort -n "$work/accepted" >"$work/acked"
acked=$(wc -l <"$work/acked")
lost=$(comm -23 "$work/acked" <(sort -un "$work/listed") | wc -l)
dups=$(uniq -d "$work/listed" | wc -l)
echo "kill-restart: $kills SIGKILLs, $acked requests acknowledged with a 201, $lost of them missing after the restarts, $dups listed twice"
[ "$lost" -eq 0 ] && [ "$dups" -eq 0 ]
