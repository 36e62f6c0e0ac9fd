# shellcheck shell=bash
# The command line of the project's shell tools (packaging/image/build-image.sh,
# tests/vm/run.sh, tests/image/run.sh, scripts/soak.sh), read one way: long
# options, -h/--help printing the script's own usage comment, and a clear
# refusal naming the tool. Sourced, not run.
#
# args_parse PROG SPEC... -- "$@"
#   SPEC  --OPTION=VAR     the option takes a value, stored in the variable VAR
#         --OPTION=VAR:V   a flag: VAR is set to V
# A missing value or an unknown argument: "PROG: ..." on stderr, exit 2.
args_parse() {
  local _args_prog=$1 _args_spec _args_var
  local -a _args_specs=()
  shift
  while [ $# -gt 0 ] && [ "$1" != -- ]; do
    _args_specs+=("$1")
    shift
  done
  [ $# -gt 0 ] && shift
  while [ $# -gt 0 ]; do
    case $1 in -h | --help) args_usage; exit 0 ;; esac
    for _args_spec in "${_args_specs[@]}"; do
      [ "$1" = "${_args_spec%%=*}" ] || continue
      _args_var=${_args_spec#*=}
      if [[ $_args_var == *:* ]]; then
        printf -v "${_args_var%%:*}" '%s' "${_args_var#*:}"
        shift
      else
        [ $# -ge 2 ] || { echo "$_args_prog: $1 needs a value (try --help)" >&2; exit 2; }
        printf -v "$_args_var" '%s' "$2"
        shift 2
      fi
      continue 2
    done
    echo "$_args_prog: unknown argument '$1' (try --help)" >&2
    exit 2
  done
}

# The script's usage: its first comment block after the #! line, without the
# leading "# " (so it is never a line more or less than the comment).
args_usage() {
  awk 'NR == 1 { next } /^#/ { sub(/^# ?/, ""); print; next } { exit }' "$0"
}
