#!/usr/bin/env bash
# Fills the seed corpora of the fuzz targets: fuzz/seeds.sh OUTDIR makes
#   OUTDIR/case_reader  cases/*.yaml, models/*.yaml, tests/data/**/*.yaml
#   OUTDIR/c81_reader   airfoils/*.c81, tests/data/**/*.c81
#   OUTDIR/case_reader.dict  a libFuzzer dictionary: the case schema's key names
# The case reader's target runs in a flat sandbox holding the blade and airfoil files under
# their bare names (fuzz/fuzz_case_reader.cpp), so the paths of blade files and airfoil
# tables are cut to their file names here ("../models/a.yaml" becomes "a.yaml").
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: fuzz/seeds.sh OUTDIR}
rm -rf "$out/case_reader" "$out/c81_reader"
mkdir -p "$out/case_reader" "$out/c81_reader"
n=0
while IFS= read -r f; do
  n=$((n + 1))
  sed -E 's#((blade|airfoil): *)[^ ,}\#]*/([^/ ,}\#]+)#\1\3#g' "$f" \
    > "$out/case_reader/$n-$(basename "$f")"
done < <(find cases models tests/data -name '*.yaml' | sort)
n=0
while IFS= read -r f; do
  n=$((n + 1))
  cp "$f" "$out/c81_reader/$n-$(basename "$f")"
done < <(find airfoils tests/data -name '*.c81' | sort)
# Every key of the schema's tables, as "key:" (docs/case_schema.md is generated from it).
grep -oE '^\| `[A-Za-z_0-9]+`' docs/case_schema.md | sed -E 's/^\| `(.*)`/"\1:"/' | sort -u \
  > "$out/case_reader.dict"
echo "seeds: $(ls "$out/case_reader" | wc -l) case files, $(ls "$out/c81_reader" | wc -l) C81" \
  "tables, $(wc -l < "$out/case_reader.dict") dictionary entries"
