#!/usr/bin/env bash
# Fails when a file in include/ or src/ is over 400 lines, or a function body there over 80.
#   bash scripts/check_sizes.sh
# A function is a line ending in '{' that closes a parameter list (not a namespace, class,
# control statement or initializer); its length runs to the matching '}'. Brace counting
# ignores braces in // comments, which is enough for this code base's style (clang-format).
set -euo pipefail
cd "$(dirname "$0")/.."
files=$(git ls-files -co --exclude-standard include src | grep -E '\.(hpp|hxx|cpp|in)$')
status=0
for f in $files; do
  n=$(wc -l <"$f")
  if ((n > 400)); then echo "$f: $n lines (limit 400)"; status=1; fi
done
# shellcheck disable=SC2086
awk -v limit=80 '
  FNR == 1 { depth = 0; in_fn = 0 }
  {
    line = $0; sub(/\/\/.*/, "", line)
    s = line; gsub(/^[ \t]+|[ \t]+$/, "", s)
    if (!in_fn && s ~ /\)[^;{}]*\{$/ && s !~ /^(namespace|struct|class|enum|union|if|for|while|switch|else|do|try|catch|\} *else)\b/ &&
        s !~ /(^|[^=!<>])=[^=]/ && s !~ /^(return|case)\b/) {
      in_fn = 1; start = FNR; base = depth; head = s
    }
    opens = gsub(/\{/, "{", line); closes = gsub(/\}/, "}", line)
    depth += opens - closes
    if (in_fn && depth <= base) {
      len = FNR - start + 1
      if (len > limit) { printf "%s:%d: function of %d lines (limit %d): %s\n", FILENAME, start, len, limit, substr(head, 1, 70); bad = 1 }
      in_fn = 0
    }
  }
  END { exit bad }
' $files || status=1
if ((status == 0)); then echo "sizes: $(echo "$files" | wc -l) files <= 400 lines, functions <= 80 lines"; fi
exit $status
