#!/usr/bin/env bash
# The wall kernel over every row (A: SimOptions::walls_visit_every_row) against the rows near a wall (B:
# find_wall_rows, kokkos_kernels/walls.hpp; the same forces), on scene "settle", Serial and OpenMP,
# interleaved in one run on this machine (run_ab.sh; results before 2026-12-21 came from an earlier copy of it
# with "every_row"/"near_rows" keys):
#   bench/settle/run_wall_rows_ab.sh [REPEATS] [THREADS] > bench/results/settle_wall_rows_DATE.json
exec "$(dirname "${BASH_SOURCE[0]}")/run_ab.sh" "walls=all" "" "$@"
