#!/usr/bin/env bash
# Runs a command that must succeed and write the given files: passes only if
# it exits 0 and every file exists afterwards and is not empty (stale copies
# are removed first).
# usage: expect_outputs.sh DIR "FILE..." COMMAND [ARGS...]
set -u
directory=$1
files=$2
shift 2
for f in $files; do rm -f "$directory/$f"; done
"$@"
status=$?
if [ "$status" -ne 0 ]; then
  echo "expect_outputs: the command failed (exit $status)" >&2
  exit 1
fi
for f in $files; do
  if [ ! -s "$directory/$f" ]; then
    echo "expect_outputs: $directory/$f was not written" >&2
    exit 1
  fi
done
echo "expect_outputs: exit 0 and all of: $files"
