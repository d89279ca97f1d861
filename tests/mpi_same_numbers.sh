#!/bin/sh
# One process and two MPI ranks give the same summary: every number within 1e-9 relative
# (the wall time of each point excepted). usage: mpi_same_numbers.sh COLIBRI CASE WORKDIR
set -eu
colibri=$1
case_file=$2
work=$3
name=$(basename "$case_file" .yaml)
mkdir -p "$work"
# Open MPI refuses root without these (CI runs as root); --oversubscribe for 1-core machines.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
"$colibri" run "$case_file" --quiet --output "$work/$name.np1.h5" --summary "$work/$name.np1.json" >/dev/null
mpirun -np 2 --oversubscribe "$colibri" run "$case_file" --quiet --output "$work/$name.np2.h5" \
  --summary "$work/$name.np2.json" >/dev/null
exec /usr/bin/python3 "$(dirname "$0")/compare_summaries.py" "$work/$name.np1.json" \
  "$work/$name.np2.json" --rtol 1e-9 --ignore seconds
