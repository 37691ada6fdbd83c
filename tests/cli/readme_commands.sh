#!/usr/bin/env bash
# Runs every command line of the project's tools shown in the given Markdown files, so that the
# README and docs cannot advertise a flag a tool rejects.
#
# A command is an inline code span (`...`) or a line of a fenced code block whose first word is
# one of the tools built in BIN_DIR. Two kinds:
#  - a concrete command (a value after a flag, no '[', '|', '...' or upper-case placeholder):
#    run in a scratch directory (linked to the repository's entries) with a time limit; it must
#    exit 0;
#  - a synopsis (`fig12_swimming [--csv PREFIX --png]`), a bare tool name or a mention of flags
#    alone (`maneuver --model`): every --flag it names must appear in the tool's --help output,
#    which must exit 0.
# Usage: readme_commands.sh BIN_DIR FILE.md [FILE.md ...]
set -uo pipefail
bin="$(cd "$1" && pwd)"
shift
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
# Relative paths in the docs (data/vehicles/..., examples/...) are relative to the repository
# root, the directory of the first Markdown file: the scratch directory links its entries.
root="$(cd "$(dirname "$1")" && pwd)"
for entry in "$root"/*; do ln -s "$entry" "$scratch/" 2>/dev/null || true; done
tools=()
for exe in "$bin"/*; do
  [ -x "$exe" ] && [ -f "$exe" ] && tools+=("$(basename "$exe")")
done
is_tool() {
  local t
  for t in "${tools[@]}"; do [ "$t" = "$1" ] && return 0; done
  return 1
}

commands=()
for md in "$@"; do
  # Inline code spans.
  while IFS= read -r span; do commands+=("$span"); done < <(grep -o '`[^`]*`' "$md" | sed 's/^`//; s/`$//')
  # Lines of fenced code blocks (sh, console, text), without a leading "$ ".
  while IFS= read -r line; do commands+=("$line"); done < <(awk '
    /^```/ { inside = !inside; next }
    inside { sub(/^\$ /, ""); print }' "$md")
done

ran=0
failed=0
declare -A seen
for cmd in "${commands[@]}"; do
  cmd="${cmd%%#*}"                    # drop a trailing shell comment
  cmd="${cmd%"${cmd##*[![:space:]]}"}" # drop trailing blanks (no subshell: ~1300 candidates)
  first="${cmd%% *}"
  is_tool "$first" || continue
  [ -n "${seen[$cmd]:-}" ] && continue
  seen[$cmd]=1
  ran=$((ran + 1))
  # A mention of flags alone (`maneuver --model`, `maneuver --help`) is checked like a synopsis.
  read -r -a words <<<"$cmd"
  # A bare tool name (`maneuver`) is a mention too: its --help must work.
  mention=1
  for w in "${words[@]:1}"; do [[ "$w" == --* ]] || mention=0; done
  if [[ $mention -eq 1 || "$cmd" == *"["* || "$cmd" == *"|"* || "$cmd" == *"..."* || "$cmd" =~ [[:space:]][A-Z]{2,} ]]; then
    help="$("$bin/$first" --help 2>&1)"
    if [ $? -ne 0 ]; then
      echo "FAIL (synopsis): '$first --help' did not exit 0 (for: $cmd)"
      failed=$((failed + 1))
      continue
    fi
    for flag in $(echo "$cmd" | grep -o -- '--[a-z][a-z0-9-]*' | grep -vx -- '--help'); do
      if ! grep -q -- "$flag" <<<"$help"; then
        echo "FAIL (synopsis): $cmd: '$flag' is not in '$first --help'"
        failed=$((failed + 1))
      fi
    done
    continue
  fi
  # Shell words as a reader would type them (quotes group "20,0,1;20,20,2"); the docs are ours.
  eval "argv=($cmd)"
  out="$(cd "$scratch" && timeout 120 "$bin/${argv[0]}" "${argv[@]:1}" 2>&1 </dev/null)"
  rc=$?
  if [ $rc -ne 0 ]; then
    echo "FAIL (exit $rc): $cmd"
    echo "$out" | tail -5 | sed 's/^/    /'
    failed=$((failed + 1))
  fi
done
echo "readme commands: $((ran - failed)) passed, $failed failed"
[ "$ran" -gt 0 ] || { echo "no tool command found in: $*"; exit 1; }
[ "$failed" -eq 0 ]
