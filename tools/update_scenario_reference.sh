#!/usr/bin/env bash
# Regenerates the key tables of docs/scenario-files.md from the loader's field table (`srsplan reference`),
# between the page's scenario-reference markers. Usage: tools/update_scenario_reference.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
srsplan="${1:-build}/app/srsplan"
[ -x "$srsplan" ] || { echo "update_scenario_reference: no $srsplan (build srsplan first)" >&2; exit 2; }
page=docs/scenario-files.md
table=$(mktemp)
trap 'rm -f "$table"' EXIT
"$srsplan" reference >"$table"
python3 - "$page" "$table" <<'PY'
import sys
page, table = sys.argv[1], sys.argv[2]
text = open(page, encoding="utf-8").read()
begin = "<!-- scenario-reference:begin (srsplan reference) -->\n"
end = "<!-- scenario-reference:end -->"
a, b = text.index(begin) + len(begin), text.index(end)
open(page, "w", encoding="utf-8").write(text[:a] + open(table, encoding="utf-8").read() + text[b:])
PY
echo "update_scenario_reference: $page regenerated"
