#!/usr/bin/env bash
# A bad-input check for the meshblend program: puts a known summary.json into
# DIR, runs a command that must fail with a message matching REGEX, and
# passes only if that summary.json is still there, unchanged.
# usage: expect_failure_keeps_summary.sh DIR REGEX COMMAND [ARGS...]
set -u
directory=$1
shift
mkdir -p "$directory"
sentinel='{"earlier": "result"}'
printf '%s\n' "$sentinel" > "$directory/summary.json"
"$(dirname "$0")/expect_failure.sh" "$@" || exit 1
if [ "$(cat "$directory/summary.json")" != "$sentinel" ]; then
  echo "expect_failure_keeps_summary: the earlier summary.json was changed" >&2
  exit 1
fi
echo "expect_failure_keeps_summary: the earlier summary.json is untouched"
