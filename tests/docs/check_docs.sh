#!/usr/bin/env bash
# The docs in line with the code (ctest Docs.InLineWithTheCode): every `docs/method.md §n` cited in
# the sources names a section of docs/method.md; every subcommand of `gimbal --help`, and each of its
# options, is in docs/cli.md; nothing refers to files outside the repository.
# usage: check_docs.sh SOURCE_DIR GIMBAL_PROGRAM
set -uo pipefail
root="$1"
gimbal="$2"
cd "$root"
fail=0

# 1. method.md sections: "## 4. ..." is §4, "### 4.1 ..." is §4.1
sections=$(grep -oE '^#{2,3} [0-9]+(\.[0-9]+)?[. ]' docs/method.md | grep -oE '[0-9]+(\.[0-9]+)?' | sort -u)
cited=$(git ls-files '*.cc' '*.h' '*.md' | xargs grep -ohE 'method\.md (\(|, )?§[0-9]+(\.[0-9]+)?(, §[0-9]+(\.[0-9]+)?)*' |
        grep -oE '§[0-9]+(\.[0-9]+)?' | tr -d '§' | sort -u)
for c in $cited; do
  if ! grep -qx "$c" <<<"$sections"; then
    echo "docs/method.md has no section $c, which is cited in:"; git grep -n "§$c\b" -- '*.cc' '*.h' '*.md' | head -3
    fail=1
  fi
done

# 2. docs/cli.md: each subcommand and each of its long options
subcommands=$("$gimbal" --help | awk '/^Subcommands:/ {on = 1; next} on && NF {print $1}')
[ -n "$subcommands" ] || { echo "cannot list the subcommands of $gimbal"; exit 1; }
for s in $subcommands; do
  grep -q "^### \`gimbal $s" docs/cli.md || { echo "docs/cli.md has no section for 'gimbal $s'"; fail=1; }
  for o in $("$gimbal" "$s" --help | grep -oE '^\s+(-[a-z],)?--[a-z-]+' | grep -oE -- '--[a-z-]+' | grep -v -- '--help'); do
    grep -q -- "$o" docs/cli.md || { echo "docs/cli.md does not mention 'gimbal $s $o'"; fail=1; }
  done
done

# 3. no references to files outside the repository (the validation data's provenance note and the
#    raw benchmark output are records of where things came from, not references to read)
outside=$(git grep -nE '\.\./shared|/work/|(^|[^a-z_/])DESIGN\.md|reference/(method|render|aesthetics)\.md|aesthetics\.md' -- \
          ':!tests/validation/data/README.md' ':!bench/results.md' ':!tests/docs/check_docs.sh' || true)
if [ -n "$outside" ]; then echo "references to files outside the repository:"; echo "$outside"; fail=1; fi

[ "$fail" = 0 ] && echo "docs: $(wc -w <<<"$cited") method.md sections cited, $(wc -w <<<"$subcommands") subcommands documented, no outside references"
exit $fail
