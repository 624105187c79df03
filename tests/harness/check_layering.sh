#!/usr/bin/env bash
# Checks the library's layering: every `#include <meshblend/X/...>` in
# include/meshblend/<folder>/ and source/<folder>/ must name a folder X that
# <folder> may depend on. Fails naming each offending file:line and the
# rule it breaks. (ARCHITECTURE-REVIEW §4.7; like lethe's checkdeps.)
# usage: check_layering.sh SOURCE_DIR

# ---- The rules: edit here. ----------------------------------------------
# The layers, lowest first: a folder may include its own folder and the
# folders listed before it. So nothing below app/ includes app/.
layers=(base io meshfree spaces time boundary linear_algebra physics
        postprocess app)
# Folders outside the order and what they may include ('*': anything).
declare -A others=(
  [programs]='*'   # source/programs: the mains
)
# -------------------------------------------------------------------------

set -u
top=${1:?usage: check_layering.sh SOURCE_DIR}
cd "$top" || exit 1

declare -A rank
for i in "${!layers[@]}"; do rank[${layers[$i]}]=$i; done

# allowed FOLDER: the folders FOLDER may include, for the messages.
allowed() {
  if [ -n "${others[$1]+x}" ]; then
    echo "${others[$1]}"
  else
    echo "${layers[*]:0:$((rank[$1] + 1))}"
  fi
}

violations=0
checked=0
report() { # file:line, rule
  echo "$1: $2"
  violations=$((violations + 1))
}

mapfile -t files < <(find include/meshblend source -mindepth 1 -type f \
                       \( -name '*.h' -o -name '*.cc' \) | sort)
declare -A unknown_reported
for file in "${files[@]}"; do
  root=${file%%/meshblend/*}
  [ "$root" = "$file" ] && root=source || root=include/meshblend
  folder=${file#"$root"/}
  case $folder in
    */*) folder=${folder%%/*} ;;
    *) continue ;; # a file directly in include/meshblend/ or source/
  esac
  if [ -z "${rank[$folder]+x}" ] && [ -z "${others[$folder]+x}" ]; then
    if [ -z "${unknown_reported[$root/$folder]+x}" ]; then
      unknown_reported[$root/$folder]=1
      report "$root/$folder/" "folder '$folder' is not in the layer table (check_layering.sh); its files are not checked"
    fi
    continue
  fi
  while IFS=: read -r line text; do
    target=$(sed -E 's|.*#[[:space:]]*include[[:space:]]*<meshblend/([^/>]+)/.*|\1|' <<< "$text")
    checked=$((checked + 1))
    [ "${others[$folder]:-}" = '*' ] && continue
    if [ -z "${rank[$target]+x}" ]; then
      report "$file:$line" "$folder includes meshblend/$target/, a folder not in the layer table ($folder may include: $(allowed "$folder"))"
    elif [ -n "${others[$folder]+x}" ]; then
      case " ${others[$folder]} " in
        *" $target "*) ;;
        *) report "$file:$line" "$folder may include only: ${others[$folder]}; not meshblend/$target/" ;;
      esac
    elif [ "${rank[$target]}" -gt "${rank[$folder]}" ]; then
      report "$file:$line" "$folder must not include meshblend/$target/: $target is above $folder ($folder may include: $(allowed "$folder"))"
    fi
  done < <(grep -nE '^[[:space:]]*#[[:space:]]*include[[:space:]]*<meshblend/[^/>]+/' "$file")
done

if [ "$violations" -gt 0 ]; then
  echo "check_layering: $violations violations (of $checked includes in ${#files[@]} files);" \
       "the order, lowest first: ${layers[*]}" >&2
  exit 1
fi
echo "check_layering: $checked includes in ${#files[@]} files follow the layers: ${layers[*]}"
