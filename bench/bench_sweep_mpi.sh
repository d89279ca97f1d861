#!/bin/sh
# Stability sweeps on 1 and 2 MPI ranks (rotor issue benchmark). For each case, three runs
# per rank count; prints the best sweep time (inside colibri: model, equilibria, eigen
# analyses, bisection, gather), the best wall time (with process and MPI start-up), the
# speed-up of the sweep, rank 0's peak memory and the stability boundaries found (the
# tests compare them with the independent models). "fan40" is
# cases/hover_aeroelastic_fan_plot.yaml with 40 rotor speeds instead of 7.
# usage: bench/bench_sweep_mpi.sh [build-dir]      (from the repository root)
set -eu
build=${1:-build}
colibri=$build/colibri
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp" cases/.bench_fan40.yaml' EXIT
sed 's/points: 7}/points: 40}/' cases/hover_aeroelastic_fan_plot.yaml > cases/.bench_fan40.yaml
# best CMD...: sets sweep (s), wall (s), mem (KB) to the best of three runs.
best() {
  sweep="" wall="" mem=0
  for i in 1 2 3; do
    /usr/bin/time -f "%e %M" -o "$tmp/t" "$@" >"$tmp/out" 2>"$tmp/err"
    s=$(grep -E "[0-9.]+ s on [0-9]+ rank" "$tmp/err" | sed 's/.* \([0-9.]*\) s on .*/\1/')
    w=$(cut -d' ' -f1 "$tmp/t")
    if [ -z "$sweep" ] || [ "$(echo "$s < $sweep" | bc)" = 1 ]; then sweep=$s; fi
    if [ -z "$wall" ] || [ "$(echo "$w < $wall" | bc)" = 1 ]; then wall=$w; mem=$(cut -d' ' -f2 "$tmp/t"); fi
  done
}
printf "%-40s %15s %15s %8s %5s  %s\n" case "1 rank sweep/wall" "2 ranks" "speed-up" "MB" \
  "boundaries [rad/s]"
for c in ground_resonance_isotropic hammond1974_ground_resonance_undamped \
         hover_aeroelastic_fan_plot .bench_fan40; do
  best "$colibri" run "cases/$c.yaml" -o "$tmp/a.h5"
  s1=$sweep w1=$wall m1=$mem
  edges=$(grep "stability boundary" "$tmp/out" | sed 's/.*Omega = \([0-9.]*\).*/\1/' | tr '\n' ' ')
  best mpirun -np 2 --oversubscribe "$colibri" run "cases/$c.yaml" -o "$tmp/b.h5"
  printf "%-40s %6.3f / %5.2fs %6.3f / %5.2fs %8.2f %5d  %s\n" "${c#.bench_}" "$s1" "$w1" "$sweep" \
    "$wall" "$(echo "$s1 / $sweep" | bc -l)" $((m1 / 1024)) "${edges:--}"
done
