#!/usr/bin/env bash
# The package's bash completion, sourced as bash-completion loads it, with the
# package's programs first on PATH (ROOT/usr/bin). Prints one line per case:
# what `squashpose <TAB>`, `squashpose refine --le<TAB>`, `squashpose help ba<TAB>`
# and `squashpose-viewer --scr<TAB>` offer.
#   check_completion.sh ROOT
set -euo pipefail
root=$1
export PATH="$root/usr/bin:$PATH"
source "$root/usr/share/bash-completion/completions/squashpose"
offers() {
  local function=$1
  shift
  COMP_WORDS=("$@")
  COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
  "$function"
  echo "${COMPREPLY[*]}"
}
offers _squashpose squashpose ''
offers _squashpose squashpose refine --le
offers _squashpose squashpose help ba
if [ -x "$root/usr/bin/squashpose-viewer" ]; then
  offers _squashpose_viewer squashpose-viewer --scr
fi
