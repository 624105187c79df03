#!/usr/bin/env bash
# Runs a command that must fail: passes only if it exits with a normal
# non-zero status (not killed by a signal, not an abort), its output
# (stdout + stderr) matches the given extended regular expression, and no
# exception left through a deal.II TimerOutput (whose banner would come
# before the program's own message).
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
if [ "$status" -ge 128 ]; then
  echo "expect_failure: the command ended by signal $((status - 128)) (exit $status), not with an error message" >&2
  exit 1
fi
if printf '%s\n' "$output" | grep -q "exception is currently uncaught"; then
  echo "expect_failure: an exception left through a TimerOutput (its banner is in the output)" >&2
  exit 1
fi
# deal.II wraps long messages: match against the output with runs of white
# space (line breaks included) folded into single spaces.
if ! printf '%s\n' "$output" | tr -s ' \n' '  ' | grep -Eq -- "$regex"; then
  echo "expect_failure: exit $status, but no message matching '$regex'" >&2
  exit 1
fi
echo "expect_failure: failed as expected (exit $status, message matches)"
