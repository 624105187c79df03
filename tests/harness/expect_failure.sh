#!/usr/bin/env bash
# Runs a command that must fail: passes only if it exits non-zero AND its
# output (stdout + stderr) matches the given extended regular expression.
# usage: expect_failure.sh REGEX COMMAND [ARGS...]
set -u
regex=$1
shift
output=$("$@" 2>&1)
status=$?
printf '%s\n' "$output"
if [ "$status" -eq 0 ]; then
  echo "expect_failure: the command succeeded but should have failed" >&2
  exit 1
fi
# deal.II wraps long messages: match against the output with runs of white
# space (line breaks included) folded into single spaces.
if ! printf '%s\n' "$output" | tr -s ' \n' '  ' | grep -Eq -- "$regex"; then
  echo "expect_failure: exit $status, but no message matching '$regex'" >&2
  exit 1
fi
echo "expect_failure: failed as expected (exit $status, message matches)"
