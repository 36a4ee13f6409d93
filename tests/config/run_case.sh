#!/usr/bin/env bash
# Runs one bad-input case through the real command line and checks the diagnostic.
#
#   run_case.sh STALK CASE_FILE WORK_DIR
#
# CASE_FILE is a specimen YAML whose leading comment lines form a header:
#
#   # expect: TEXT   required; the diagnostic line must contain TEXT
#   # where:  LOC    optional; the location part of the diagnostic (the text before
#                    ": error:") must end with LOC (":12:5", "materials/soft.yaml:7:3") or
#                    start with it ("command line")
#   # args:   ARGS   optional; extra arguments to `stalk build`, split like a shell does
#                    (quotes group words; nothing is expanded or executed)
#   # spec:   PATH   optional; build PATH instead of CASE_FILE (a file that does not exist)
#   # command: NAME  optional; the subcommand, `build` (default), `run` (CASE_FILE is a scene),
#                    `study` (a study file), `calibrate` (a calibration file), `diagnose` (a
#                    diagnosis file), `blind-test` (a blind-test file)
#                    or a load test, `shear`, `bend`, `tension`, `compress` (a load case)
#   # out:    MODE   optional; MODE is one of
#                      file        WORK_DIR/out is created as a regular file before the run
#                                  (so --out names a file); it must be left unchanged
#                      empty       --out is given an empty name
#                      below-file  the same file is created, and --out is WORK_DIR/out/sub (a
#                                  folder below a file); the file must be left unchanged
#
# In every value ${CASES} stands for the folder holding CASE_FILE and ${WORK} for WORK_DIR. The other comment lines
# are free text (say what the defect is). The runner cleans WORK_DIR, runs
#
#   STALK build SPEC --out WORK_DIR/out ARGS...
#
# and passes only if: the exit code is 2; stdout is empty; stderr is exactly one line,
# containing "error:", TEXT and LOC; WORK_DIR/out does not exist afterwards (with `out:`, it is
# still the same regular file). On success it prints the diagnostic, so ctest -V (and the
# test log) shows each message.
set -u

if [[ $# -ne 3 ]]; then
  echo "usage: run_case.sh STALK CASE_FILE WORK_DIR" >&2
  exit 1
fi
stalk=$1
case_file=$2
work=$3
cases=$(cd "$(dirname "$case_file")" && pwd)
name=$(basename "$case_file" .yaml)

fail() {
  echo "FAIL config.$name: $*"
  exit 1
}

[[ -x "$stalk" ]] || fail "no stalk executable at '$stalk'"
[[ -f "$case_file" ]] || fail "no case file '$case_file'"

# --- header ----------------------------------------------------------------------------------
expect="" where="" args_line="" spec="$case_file" out_mode="" command=build
have_expect=0
while IFS= read -r line || [[ -n "$line" ]]; do
  [[ "$line" == \#* ]] || break
  body=${line#\#}
  body=${body# }
  field=${body%%:*}
  value=${body#*:}
  value=${value# }
  value=${value//'${CASES}'/$cases}
  value=${value//'${WORK}'/$work}
  case "$field" in
    expect) expect=$value; have_expect=1 ;;
    where) where=$value ;;
    args) args_line=$value ;;
    spec) spec=$value ;;
    out) out_mode=$value ;;
    command) command=$value ;;
  esac
done < "$case_file"

case "$command" in
  build | run | shear | bend | tension | compress | study | calibrate | diagnose | blind-test) ;;
  *) fail "unknown '# command: $command' (expected build, run, shear, bend, tension, compress, study, calibrate, diagnose or blind-test)" ;;
esac
[[ $have_expect -eq 1 && -n "$expect" ]] || fail "the header has no '# expect: TEXT' line"
case "$out_mode" in
  "" | file | below-file | empty) ;;
  *) fail "unknown '# out: $out_mode' (expected 'file', 'below-file' or 'empty')" ;;
esac

args=()
if [[ -n "$args_line" ]]; then
  # xargs splits on blanks and honours quotes without evaluating anything.
  mapfile -d '' args < <(printf '%s\n' "$args_line" | xargs printf '%s\0') ||
    fail "cannot split '# args: $args_line'"
fi

# --- run -------------------------------------------------------------------------------------
rm -rf -- "$work"
mkdir -p -- "$work" || fail "cannot create the work folder '$work'"
out="$work/out"
out_arg=$out
marker="this file stands in the way of --out"
if [[ "$out_mode" == empty ]]; then
  out_arg=""
elif [[ -n "$out_mode" ]]; then
  printf '%s\n' "$marker" > "$out"
  [[ "$out_mode" == below-file ]] && out_arg="$out/sub"
fi

"$stalk" "$command" "$spec" --out "$out_arg" "${args[@]}" > "$work/stdout" 2> "$work/stderr"
rc=$?

shown_cmd="$stalk $command $spec --out $out_arg${args_line:+ $args_line}"
report() {
  echo "command: $shown_cmd"
  echo "exit code: $rc"
  echo "--- stdout ---"; cat "$work/stdout"
  echo "--- stderr ---"; cat "$work/stderr"
  echo "--------------"
}
check_fail() {
  report
  fail "$*"
}

# --- checks ----------------------------------------------------------------------------------
[[ $rc -eq 2 ]] || check_fail "expected exit code 2 (bad input), got $rc"
[[ ! -s "$work/stdout" ]] || check_fail "expected nothing on stdout"

mapfile -t lines < "$work/stderr"
newlines=$(wc -l < "$work/stderr")
if [[ ${#lines[@]} -ne 1 || $newlines -ne 1 || -z "${lines[0]}" ]]; then
  check_fail "expected exactly one diagnostic line on stderr, got ${#lines[@]} line(s)"
fi
diag=${lines[0]}

[[ "$diag" == *"error:"* ]] || check_fail "the diagnostic has no 'error:'"
[[ "$diag" == *"$expect"* ]] ||
  check_fail "the diagnostic does not contain the expected text:
  expected: $expect
  got:      $diag"

if [[ -n "$where" ]]; then
  location=${diag%%: error:*}
  [[ "$location" != "$diag" ]] || location=${diag%%error:*}
  if [[ "$location" != *"$where" && "$location" != "$where"* ]]; then
    check_fail "the diagnostic is not at the expected place:
  expected location: $where
  got location:      $location"
  fi
fi

if [[ -n "$out_mode" && "$out_mode" != empty ]]; then
  [[ -f "$out" && ! -L "$out" ]] || check_fail "--out file '$out' was replaced or removed"
  [[ "$(cat "$out")" == "$marker" ]] || check_fail "--out file '$out' was changed"
else
  [[ ! -e "$out" && ! -L "$out" ]] || check_fail "bad input must not create '$out'"
fi

echo "ok config.$name: $diag"
exit 0
