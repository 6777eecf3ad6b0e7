#!/usr/bin/env bash
# Every C++ file of the tree is as clang-format-14 writes it with the repository's .clang-format,
# so that a diff shows what changed and nothing of how it was typed. Fix with:
#   git ls-files '*.cpp' '*.h' | xargs clang-format-14 -i
#   tests/lint/clang_format.sh SOURCE_DIR
set -euo pipefail
src=$(cd "$1" && pwd)
format=$(command -v clang-format-14 || true)
if [ -z "$format" ]; then
  echo "clang_format.sh: clang-format-14 not found (tools/install-deps.sh installs it)" >&2
  exit 1
fi
cd "$src"
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files '*.cpp' '*.h')
else
  mapfile -t files < <(find core detect eventcam render sim scenes tools tests \( -name '*.cpp' -o -name '*.h' \) | sort)
fi
bad=()
for f in "${files[@]}"; do
  [ -f "$f" ] || continue
  "$format" --style=file "$f" | cmp -s - "$f" || bad+=("$f")
done
if [ ${#bad[@]} -gt 0 ]; then
  echo "clang_format.sh: ${#bad[@]} files are not formatted (git ls-files '*.cpp' '*.h' | xargs clang-format-14 -i):" >&2
  printf '  %s\n' "${bad[@]}" >&2
  exit 1
fi
echo "clang_format.sh: ${#files[@]} files formatted as .clang-format says"
