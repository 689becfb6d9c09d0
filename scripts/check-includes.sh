#!/usr/bin/env bash
# Checks the stage edges of the library: each stage src/isc/<stage>/ may
# include "isc/<other>/..." only for a stage its CMakeLists.txt declares,
# directly or through the stages it declares (every isc_<other> or
# isc::<other> named there, PUBLIC or PRIVATE, comments aside), and no two
# stages may declare each other, however far round. Prints each offence as
# `file:line: ...` and exits 1 if there is one, 0 otherwise.
#   scripts/check-includes.sh [SRC_DIR]   (default src/isc)
set -euo pipefail
cd "$(dirname "$0")/.."
root=${1:-src/isc}
[[ -d $root ]] || { echo "$0: no folder $root" >&2; exit 2; }

declare -A declared  # stage -> its declared stages, space-separated
mapfile -t stages < <(find "$root" -mindepth 2 -maxdepth 2 -name CMakeLists.txt -printf '%h\n' | xargs -n1 basename |
  LC_ALL=C sort)
declare -A is_stage
for s in "${stages[@]}"; do is_stage[$s]=1; done
for s in "${stages[@]}"; do
  deps=$(sed -e 's/#.*//' "$root/$s/CMakeLists.txt" | grep -oE '\bisc(_|::)[a-z0-9_]+' | sed -E 's/^isc(_|::)//' |
    LC_ALL=C sort -u || true)
  list=""
  for d in $deps; do
    [[ $d != "$s" && -n ${is_stage[$d]:-} ]] && list+="$d "
  done
  declared[$s]=${list% }
done

failed=0
# Cycles: a depth-first walk; a stage met again while on the path closes one.
declare -A state  # "" unseen, 1 on the path, 2 done
path=()
walk() {
  local s=$1 d
  state[$s]=1
  path+=("$s")
  for d in ${declared[$s]}; do
    if [[ ${state[$d]:-} == 1 ]]; then
      local cycle="" seen=0 p
      for p in "${path[@]}"; do
        [[ $p == "$d" ]] && seen=1
        ((seen)) && cycle+="$p -> "
      done
      echo "$root/$s/CMakeLists.txt: stage cycle: $cycle$d"
      failed=1
    elif [[ -z ${state[$d]:-} ]]; then
      walk "$d"
    fi
  done
  unset 'path[${#path[@]}-1]'
  state[$s]=2
}
for s in "${stages[@]}"; do
  [[ -z ${state[$s]:-} ]] && walk "$s"
done

# reach STAGE: the stages STAGE builds on, transitively (cycle-safe).
reach() {
  local -A seen=()
  local todo=(${declared[$1]}) d
  while ((${#todo[@]})); do
    d=${todo[0]}
    todo=("${todo[@]:1}")
    [[ -n ${seen[$d]:-} ]] && continue
    seen[$d]=1
    todo+=(${declared[$d]})
  done
  echo "${!seen[@]}"
}

for s in "${stages[@]}"; do
  allowed=" $(reach "$s") "
  while IFS=: read -r file line text; do
    other=$(sed -E 's/.*#[[:space:]]*include[[:space:]]*["<]isc\/([^/">]+)\/.*/\1/' <<<"$text")
    [[ $other == "$s" ]] && continue
    if [[ -z ${is_stage[$other]:-} ]]; then
      echo "$file:$line: includes isc/$other/, which is not a stage of $root"
      failed=1
    elif [[ $allowed != *" $other "* ]]; then
      echo "$file:$line: includes isc/$other/ but $root/$s/CMakeLists.txt does not declare isc_$other" \
        "(declared: ${declared[$s]:-none})"
      failed=1
    fi
  done < <(grep -rnE '^[[:space:]]*#[[:space:]]*include[[:space:]]*["<]isc/[^/">]+/' "$root/$s" \
    --include='*.h' --include='*.cpp' --include='*.hpp' --include='*.cc' | LC_ALL=C sort -t: -k1,1 -k2,2n || true)
done

if ((failed)); then
  echo "check-includes: stage edges broken (see above)" >&2
  exit 1
fi
echo "check-includes: ${#stages[@]} stages, each includes only what its CMakeLists.txt declares; no cycles"
