#!/usr/bin/env bash
# Every relative link in every tracked Markdown file resolves to a file or folder in the checkout:
# a clone has nothing else to follow. Links to the web (scheme:) and to anchors alone are passed over.
#   tests/lint/markdown_links.sh SOURCE_DIR
set -euo pipefail
cd "$1"
broken=0
while IFS= read -r md; do
  dir=$(dirname "$md")
  # [text](target) and ![alt](target), the target up to a space, ')' or '#'.
  while IFS= read -r target; do
    [[ -z $target || $target == *:* ]] && continue
    if [[ ! -e "$dir/$target" ]]; then
      echo "$md: link to $target: no such file"
      broken=1
    fi
  done < <(grep -o '\]([^)# ]*' "$md" | sed 's/^](//' || true)
done < <(git ls-files '*.md')
[[ $broken == 0 ]] && echo "every relative link in $(git ls-files '*.md' | wc -l) Markdown files resolves"
exit $broken
