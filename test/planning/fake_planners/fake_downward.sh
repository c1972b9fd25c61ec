#!/bin/sh
# Fake search binary `downward` for the sas backend: records its arguments
# (FOON_FAKE_ARGS_FILE) and the task it reads on stdin (FOON_FAKE_STDIN_FILE,
# or stdin.<its pid> in the folder FOON_FAKE_STDIN_DIR),
# prints FOON_FAKE_OUTPUT, writes FOON_FAKE_PLAN (when set) to the file named
# after --internal-plan-file and exits with FOON_FAKE_EXIT (default 0); with
# FOON_FAKE_PRINT_PID set it first prints "fake pid <its pid>".
if [ -n "$FOON_FAKE_ARGS_FILE" ]; then
  for a in "$@"; do printf '%s\n' "$a"; done > "$FOON_FAKE_ARGS_FILE"
fi
if [ -n "$FOON_FAKE_STDIN_FILE" ]; then cat > "$FOON_FAKE_STDIN_FILE"; fi
if [ -n "$FOON_FAKE_STDIN_DIR" ]; then cat > "$FOON_FAKE_STDIN_DIR/stdin.$$"; fi
plan_file=sas_plan
while [ $# -gt 0 ]; do
  if [ "$1" = "--internal-plan-file" ] && [ $# -gt 1 ]; then plan_file=$2; fi
  shift
done
if [ -n "$FOON_FAKE_PRINT_PID" ]; then echo "fake pid $$"; fi
if [ -n "$FOON_FAKE_OUTPUT" ]; then printf '%s\n' "$FOON_FAKE_OUTPUT"; fi
if [ -n "$FOON_FAKE_PLAN" ]; then printf '%s\n' "$FOON_FAKE_PLAN" > "$plan_file"; fi
exit "${FOON_FAKE_EXIT:-0}"
