#!/bin/sh
# Figures: `midair paper --figures` regenerates the committed data files exactly, every SVG
# parses as XML and holds the expected number of curves, and a missing gnuplot gives the
# message that names the package. Usage: figures_test.sh MIDAIR SOURCE_DIR WORK_DIR
set -eu
midair=$1; src=$2; work=$3
rm -rf "$work"; mkdir -p "$work"
"$midair" paper --figures "$work/figs" > /dev/null
for f in "$src"/docs/figures/fig*.dat; do  # the paper's figures (atlas data is not committed)
  cmp "$f" "$work/figs/$(basename "$f")" || { echo "FAIL: $(basename "$f") differs from the committed data"; exit 1; }
done
python3 - "$work/figs" <<'PY'
import re, sys, xml.etree.ElementTree as ET
expected = {"fig2": 12, "fig3": 6, "fig4": 5, "fig5": 3, "fig6": 2, "fig7": 8, "fig8": 12}
for name, n in expected.items():
    root = ET.parse(f"{sys.argv[1]}/{name}.svg").getroot()   # raises if not well-formed XML
    ids = {e.get("id") for e in root.iter() if re.fullmatch(r"gnuplot_plot_\d+[a-z]?", e.get("id") or "")}
    assert len(ids) == n, f"{name}: {len(ids)} curves, expected {n}"
    print(f"{name}.svg: valid XML, {len(ids)} curves")
PY
# without gnuplot on PATH: exit status 1 and the package to install
set +e
PATH=/nonexistent "$midair" plot trajectory --v0 55 --angle 45 --ball baseball -o "$work/x.svg" 2> "$work/err" > "$work/out"
rc=$?
set -e
[ "$rc" -eq 1 ] || { echo "FAIL: exit status $rc without gnuplot"; exit 1; }
grep -q "gnuplot-nox" "$work/err" || { echo "FAIL: message does not name gnuplot-nox"; cat "$work/err"; exit 1; }
[ ! -s "$work/out" ] || { echo "FAIL: stdout not empty"; exit 1; }
# plot draws a user's launch too
"$midair" plot range-angle --v0 70 --ball tennis --range 60 -o "$work/L.svg" > /dev/null
python3 -c "import xml.etree.ElementTree as ET; ET.parse('$work/L.svg')"
echo "figures: all checks passed"
