#!/usr/bin/env bash
# Checks that every *.h and *.cc under include/, source/, examples/ and
# tests/ is formatted by clang-format 14 with the repository's .clang-format;
# fails listing the files that are off (and the start of their diff).
# With --fix, formats them in place instead (scripts/indent.sh).
# usage: check_format.sh [--fix] SOURCE_DIR
# CLANG_FORMAT=/path/to/clang-format picks the binary (it must be version 14).
set -u
fix=false
if [ "${1:-}" = --fix ]; then
  fix=true
  shift
fi
top=${1:?usage: check_format.sh [--fix] SOURCE_DIR}
style="file:$top/.clang-format"

clang_format=""
for candidate in "${CLANG_FORMAT:-}" clang-format-14 clang-format; do
  [ -n "$candidate" ] && command -v "$candidate" > /dev/null || continue
  if "$candidate" --version | grep -q "version 14\."; then
    clang_format=$candidate
    break
  fi
done
if [ -z "$clang_format" ]; then
  echo "check_format: no clang-format 14 (clang-format-14, or clang-format" \
       "reporting version 14; scripts/install-dependencies.sh installs it)" >&2
  exit 1
fi

cd "$top" || exit 1
mapfile -t files < <(find include source examples tests -type f \
                       \( -name '*.h' -o -name '*.cc' \) | sort)
if [ "${#files[@]}" -eq 0 ]; then
  echo "check_format: no *.h or *.cc files under $top" >&2
  exit 1
fi

if $fix; then
  "$clang_format" -style="$style" -i "${files[@]}" || exit 1
  echo "check_format: formatted ${#files[@]} files with $clang_format"
  exit 0
fi

off=()
for f in "${files[@]}"; do
  if ! "$clang_format" -style="$style" --dry-run -Werror "$f" > /dev/null 2>&1; then
    off+=("$f")
  fi
done
if [ "${#off[@]}" -eq 0 ]; then
  echo "check_format: all ${#files[@]} files are formatted ($clang_format)"
  exit 0
fi
for f in "${off[@]}"; do
  echo "--- $f: the start of what clang-format changes"
  "$clang_format" -style="$style" "$f" | diff -u "$f" - | sed -n '3,22p'
done
echo "check_format: ${#off[@]} of ${#files[@]} files are not formatted" \
     "(scripts/indent.sh formats them):" >&2
printf '  %s\n' "${off[@]}" >&2
exit 1
