#!/bin/sh
# A case gives the summary recorded in tests/data/summaries before the operating-point
# refactor (issue 17): every number within 1e-7 relative or 1e-9 absolute. Excepted, as not
# decided by the physics: the wall times and the version; the Newton residual left at the
# rounding floor (residual_norm); the count of station evaluations past a table's Mach range
# over a march (mach_out_of_range: stations on the edge flip with rounding); the MAC, track
# and energy shares of modes in repeated roots (identical blades: any basis of the shared
# space is an answer); the Newton iterations and continuation steps an equilibrium point
# took (the path to the same converged numbers: rounding in the reference geometry moves the
# iterations by one; a point of a sweep over the operating point continued from the previous
# point takes fewer of both than from rest). A case may name more such keys in
# tests/data/summaries/NAME.ignore (one per line): the path counts of a trim (iterations,
# revolutions) and the targets it drove to zero within its tolerance.
# usage: case_summary.sh COLIBRI SOURCE_DIR CASE_NAME WORKDIR
set -eu
colibri=$1
source_dir=$2
name=$3
work=$4
mkdir -p "$work"
cd "$source_dir"
"$colibri" run "cases/$name.yaml" --quiet --output "$work/$name.h5" --summary "$work/$name.json" >/dev/null
more=""
if [ -f "tests/data/summaries/$name.ignore" ]; then more=$(cat "tests/data/summaries/$name.ignore"); fi
# shellcheck disable=SC2086
exec /usr/bin/python3 tests/compare_summaries.py "tests/data/summaries/$name.json" "$work/$name.json" \
  --rtol 1e-7 --atol 1e-9 --ignore seconds colibri_version residual_norm mach_out_of_range \
  newton_iterations continuation_steps $more --repeated-roots
