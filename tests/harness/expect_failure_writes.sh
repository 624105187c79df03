#!/usr/bin/env bash
# Runs a command that must fail with a message AND leave a file behind (a
# run stopped part-way keeps what it wrote): passes only if it exits
# non-zero, its output matches the extended regular expression, and FILE
# exists afterwards with more than its header line (it is removed first).
# usage: expect_failure_writes.sh REGEX FILE COMMAND [ARGS...]
set -u
regex=$1
file=$2
shift 2
rm -f "$file"
"$(dirname "$0")/expect_failure.sh" "$regex" "$@" || exit 1
if [ ! -f "$file" ] || [ "$(wc -l < "$file")" -lt 2 ]; then
  echo "expect_failure_writes: $file was not written (or has no rows)" >&2
  exit 1
fi
echo "expect_failure_writes: $file kept $(($(wc -l < "$file") - 1)) rows"
