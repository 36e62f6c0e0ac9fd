#!/usr/bin/env bash
# scripts/lib/args.sh: options, flags, defaults, --help from the usage comment,
# and the refusals (exit 2, the tool's name first); then the same on the four
# tools that read their command line with it (only their parsing runs: --help
# and bad arguments end them before any work).
# Usage: tests/scripts/test_args.sh REPO
set -uo pipefail
repo=$(cd "${1:-$(dirname "$0")/../..}" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0
expect() {  # expect WHAT WANT GOT
  if [ "$2" != "$3" ]; then
    printf 'FAIL: %s\n  want: %s\n  got:  %s\n' "$1" "$2" "$3"
    failed=1
  fi
}

# A tool of its own: a usage comment, two options and a flag.
cat >"$work/tool.sh" <<'TOOL'
#!/usr/bin/env bash
# Does a thing.
#
# Usage: tool.sh [--out DIR] [--timeout SEC] [--strict]
set -euo pipefail
# not part of the usage
out=default timeout=5 strict=0
. "$ARGS_LIB"
args_parse tool --out=out --timeout=limit --strict=strict:1 -- "$@"
echo "out=$out limit=${limit:-unset} strict=$strict"
TOOL
export ARGS_LIB=$repo/scripts/lib/args.sh
run() { bash "$work/tool.sh" "$@" 2>&1; echo "rc $?"; }

expect "no arguments: the defaults" "out=default limit=unset strict=0
rc 0" "$(run)"
expect "values and a flag, in any order" "out=a b limit=9 strict=1
rc 0" "$(run --strict --timeout 9 --out 'a b')"
expect "a value that looks like an option is still the value" "out=--strict limit=unset strict=0
rc 0" "$(run --out --strict)"
expect "--help: the usage comment, not a line more" "Does a thing.

Usage: tool.sh [--out DIR] [--timeout SEC] [--strict]
rc 0" "$(run --help)"
expect "-h as --help" "$(run --help)" "$(run -h)"
expect "an unknown argument" "tool: unknown argument '--outt' (try --help)
rc 2" "$(run --outt x)"
expect "a positional argument" "tool: unknown argument 'x' (try --help)
rc 2" "$(run x)"
expect "a missing value" "tool: --timeout needs a value (try --help)
rc 2" "$(run --out x --timeout)"

# The tools that use it: --help is their usage comment up to the first line of
# code; a bad argument is refused with their name.
for t in packaging/image/build-image.sh:build-image tests/vm/run.sh:run.sh \
  tests/image/run.sh:image-test scripts/soak.sh:soak; do
  set -- "${t%%:*}" "${t#*:}"
  help=$(bash "$repo/$1" --help 2>&1)
  expect "$1 --help exits 0" 0 "$?"
  expect "$1 --help names the script" 1 "$(grep -c "^ *\(Usage: \)\{0,1\}$1 " <<<"$help")"
  expect "$1 --help ends with the comment" "$(sed -n '2,/^[^#]/p' "$repo/$1" | grep -c '^#')" \
    "$(wc -l <<<"$help")"
  expect "$1 refuses an unknown argument" "$2: unknown argument '--nope' (try --help)
rc 2" "$(bash "$repo/$1" --nope 2>&1; echo "rc $?")"
done

[ "$failed" = 0 ] && echo "args.sh: all checks passed"
exit "$failed"
