#!/bin/sh
# expect-output.sh PATTERN... -- COMMAND...: runs COMMAND, prints its output,
# and succeeds only if COMMAND succeeds and its output (stdout and stderr)
# matches every PATTERN (grep -E). For tests whose point is an error message.
patterns=""
while [ "$#" -gt 0 ] && [ "$1" != "--" ]; do
  patterns="$patterns
$1"
  shift
done || exit 1
[ "$1" = "--" ] && shift
output="$("$@" 2>&1)"
status=$?
printf '%s\n' "$output"
if [ "$status" -ne 0 ]; then
  echo "expect-output: the command failed with status $status"
  exit 1
fi
printf '%s\n' "$patterns" | while IFS= read -r pattern; do
  [ -z "$pattern" ] && continue
  if ! printf '%s\n' "$output" | grep -Eq -- "$pattern"; then
    echo "expect-output: no line matches: $pattern"
    exit 1
  fi
done || exit 1
