#!/usr/bin/env bash
# First command of the README: installs what is missing, builds, runs the default case (the
# fan plot of the uniform rotating cantilever), prints its summary table and draws the plot.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
mkdir -p out
./build/colibri run cases/fan_plot_uniform_beam.yaml --output out/fan_plot_uniform_beam.h5 \
  --summary out/fan_plot_uniform_beam.json
/usr/bin/python3 postproc/fan_plot.py out/fan_plot_uniform_beam.h5 -o out/fan_plot_uniform_beam.png \
  --reference tests/data/rotating_beam_uniform_flap_wright1982.csv
