#!/usr/bin/env bash
# Fails on any include that points up the layer order or into another folder's detail/.
#   bash scripts/check_layers.sh            # from anywhere inside the repository
# The order (docs/architecture.md): core → geometry → robot → scene → belief → sensing → policy
# → workspace → planning → sequencing → app → viz → cli; io reads files into scene types and
# sits beside the chain above scene; stats and granular sit beside it, drawn by viz.
# src/core/<folder>.cpp compiles <folder>'s non-template bodies and counts as that folder.
set -euo pipefail
cd "$(dirname "$0")/.."

chain=(core geometry robot scene belief sensing policy workspace planning sequencing)
# allowed <layer>: the folders a layer's files may include besides its own.
allowed() {
  local layer=$1 below=() l
  for l in "${chain[@]}"; do
    [[ $l == "$layer" ]] && { echo "${below[*]}"; return; }
    below+=("$l")
  done
  case $layer in
    io) echo "core geometry robot scene" ;;
    app) echo "${chain[*]} io stats" ;;
    viz) echo "${chain[*]} io app stats granular" ;;
    stats) echo "core" ;;
    granular) echo "core geometry stats" ;;
    *) echo "?" ;;
  esac
}

status=0
checked=0
while IFS= read -r file; do
  case $file in
    include/ece/*) layer=${file#include/ece/} ;;
    src/core/*) layer=${file#src/core/}; layer=${layer%.cpp} ;;  # compiles that folder's bodies
    src/*) layer=${file#src/} ;;
  esac
  layer=${layer%%/*}
  ok=$(allowed "$layer")
  if [[ $ok == "?" ]]; then
    echo "$file: folder '$layer' has no place in the layer order (scripts/check_layers.sh)"
    status=1
    continue
  fi
  checked=$((checked + 1))
  while IFS=: read -r line dep path; do
    [[ -z $dep ]] && continue
    if [[ $path == */detail/* && $dep != "$layer" ]]; then
      echo "$file:$line: includes ece/$dep/$path, the detail/ of another folder"
      status=1
    fi
    [[ $dep == "$layer" ]] && continue
    if [[ " $ok " != *" $dep "* ]]; then
      echo "$file:$line: $layer may not include ece/$dep/$path (it may include: ${ok:-nothing})"
      status=1
    fi
  done < <(grep -nE '^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"]ece/[a-z_]+/' "$file" |
           sed -E 's/^([0-9]+):.*[<"]ece\/([a-z_]+)\/([^">]*)[">].*/\1:\2:\3/')
  # Calls into another folder's detail namespace count as well.
  while IFS=: read -r line ns; do
    if [[ $ns != "$layer" ]]; then
      echo "$file:$line: calls $ns::detail::, the detail namespace of another folder"
      status=1
    fi
  done < <(grep -noE '\b[a-z_]+::detail::' "$file" | sed -E 's/^([0-9]+):([a-z_]+)::detail::/\1:\2/' |
           grep -vE ':(std|Eigen|nlohmann|nanoflann)$' || true)
done < <(git ls-files -co --exclude-standard include/ece src | grep -E '\.(hpp|hxx|cpp|in)$')
if ((status == 0)); then echo "layers: $checked files, no upward or detail/ include"; fi
exit $status
