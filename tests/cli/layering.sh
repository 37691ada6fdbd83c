#!/usr/bin/env bash
# The house's floors (docs: README "Layout"): a header of include/lumbricus/<module>/ includes
# only modules on its own floor or below. Floors, bottom up: 1 core; 2 vehicle, gait,
# integration; 3 models, analysis, control; 4 multimode; 5 io, presets; 6 external (optional
# adapters). The deprecated 0.1 paths (one-line forwarding headers marked "Deprecated path")
# are the only exception. Usage: layering.sh INCLUDE_DIR; exit 1 listing every violation.
set -euo pipefail
root="${1:?usage: layering.sh INCLUDE_DIR}"
floor() {
  case "$1" in
    core) echo 1 ;;
    vehicle | gait | integration) echo 2 ;;
    models | analysis | control) echo 3 ;;
    multimode) echo 4 ;;
    io | presets) echo 5 ;;
    external) echo 6 ;;
    *) echo 0 ;;
  esac
}
bad=0
checked=0
while IFS= read -r -d '' file; do
  rel="${file#"$root"/lumbricus/}"
  module="${rel%%/*}"
  [ "$module" = "$rel" ] && continue  # umbrellas (lumbricus.hpp, <module>.hpp) include their own
  own=$(floor "$module")
  if [ "$own" = 0 ]; then
    echo "layering: $rel: module '$module' has no floor (add it to tests/cli/layering.sh)"
    bad=1
    continue
  fi
  grep -q "Deprecated path" "$file" && continue
  checked=$((checked + 1))
  while IFS= read -r inc; do
    target="${inc#lumbricus/}"
    tmod="${target%%/*}"
    tmod="${tmod%.hpp}"
    tf=$(floor "$tmod")
    if [ "$tf" = 0 ] || [ "$tf" -gt "$own" ]; then
      echo "layering: $rel (floor $own) includes <$inc> (floor $tf)"
      bad=1
    fi
  done < <(sed -n 's/^#include <\(lumbricus\/[^>]*\)>.*/\1/p' "$file")
done < <(find "$root/lumbricus" -name '*.hpp' -print0)
if [ "$checked" -lt 20 ]; then
  echo "layering: only $checked headers checked under $root: wrong directory?"
  exit 1
fi
[ "$bad" = 0 ] && echo "layering: $checked headers, every include on its floor or below"
exit "$bad"
