#!/usr/bin/env bash
# The `reproduce` benchmark (issue 20's target: <= 8 s wall on a 2-core
# machine, PDF included): a release build runs `rotmod reproduce` once and
# prints where the wall time goes, from the times its progress lines reach
# stderr and from a pdflatex shim on PATH that times each pass. Not a test:
# wall time depends on the machine and its load, so the load (`uptime`)
# is printed with the figures.
#   bash .ci/bench-reproduce.sh [OUT_FOLDER]
set -euo pipefail
cd "$(dirname "$0")/.."
target=${CARGO_TARGET_DIR:-target}
# ROTMOD_BIN: time that binary instead (no build), e.g. to try this script.
if [ -z "${ROTMOD_BIN:-}" ]; then cargo build --release --quiet; fi
bin=${ROTMOD_BIN:-$target/release/rotmod}
out=${1:-$(mktemp -d)/report}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The shim: one line per pass (start and end, in seconds since the epoch).
real_pdflatex=$(command -v pdflatex || true)
if [ -n "$real_pdflatex" ]; then
  mkdir -p "$work/bin"
  cat > "$work/bin/pdflatex" <<SHIM
#!/usr/bin/env bash
start=\$(date +%s.%N)
"$real_pdflatex" "\$@"
rc=\$?
echo "\$start \$(date +%s.%N) \${@: -1}" >> "$work/passes"
exit \$rc
SHIM
  chmod +x "$work/bin/pdflatex"
fi

echo "machine: $(nproc) cores; load before: $(uptime | sed 's/.*load average: //')"
start=$(date +%s.%N)
PATH="$work/bin:$PATH" "$bin" reproduce --out "$out" 2>&1 >/dev/null |
  while IFS= read -r line; do echo "$(date +%s.%N) $line"; done > "$work/progress"
end=$(date +%s.%N)

# Phases, by the progress line that ends each (see write_all in
# src/output/reports/reproduce.rs for the order).
at() { grep -m1 -F "$1" "$work/progress" | cut -d' ' -f1; }
last_before() { grep -F "$1" "$work/progress" | tail -1 | cut -d' ' -f1; }
span() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%6.2f", b - a }'; }
# The Monte-Carlo and all that does not depend on it (Fig. 3 and its bands,
# efficiency, verdicts, quadrature cross-check, schemes, gyros, SymPy text)
# are computed side by side before the files after table2.md are written,
# so they are one phase.
t_table2=$(at "table2.md")
t_matrices=$(at "matrices.tex")
t_report=$(at "report.tex")
printf '%-58s %s s\n' "Table 1 and Table 2 (exact)" "$(span "$start" "$t_table2")"
printf '%-58s %s s\n' "Table 2 noise (Monte-Carlo), beside it the rest" "$(span "$t_table2" "$t_matrices")"
printf '%-58s %s s\n' "the files written, the SVGs drawn" "$(span "$t_matrices" "$t_report")"
if [ -s "$work/passes" ]; then
  n=0
  while read -r a b input; do
    n=$((n + 1))
    printf '%-58s %s s\n' "pdflatex pass $n ($input)" "$(span "$a" "$b")"
  done < "$work/passes"
  printf '%-58s %s s\n' "pdflatex, all passes and between" "$(span "$t_report" "$end")"
else
  echo "pdflatex: not on PATH (no PDF; the total below is without it)"
fi
printf '%-58s %s s\n' "total (wall)" "$(span "$start" "$end")"
echo "load after: $(uptime | sed 's/.*load average: //')"
