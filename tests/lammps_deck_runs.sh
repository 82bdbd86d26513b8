#!/usr/bin/env bash
# LAMMPS runs a deck of repose export lammps to a heap that repose measure aor --dump measures
# (a smaller cylinder of bench/peers/aor_validation.toml: about 450 disks, 10-30 s). With LAW =
# hertz_mindlin, designs/quick.toml's test in that cylinder under Hertz-Mindlin (spheres, E
# softened to 1e5 Pa, impact speed 0.6 m/s: about 600 spheres, 10-20 s). Exits 77 (skipped, ctest
# SKIP_RETURN_CODE) when lmp is not installed: CI has no LAMMPS. With LAW = space, the 3D test of
# designs/quick3d.toml in a 9 mm tube filled to 10 mm on a 24 mm plate (about 990 spheres of
# 0.8-1.0 mm, 10-30 s), its cone measured in three directions.
#
#   tests/lammps_deck_runs.sh REPOSE SOURCE WORK [LAW]
set -euo pipefail
repose=$1 source=$2 law=${4:-linear} work=$3/lammps_deck_runs_${4:-linear}
command -v lmp > /dev/null || { echo "lmp not found: skipped (apt-get install lammps)"; exit 77; }
rm -rf "$work" && mkdir -p "$work"
small=(--set test.cylinder_diameter=8e-3 --set test.cylinder_height=14e-3
       --set test.plate_width=16e-3)
if [ "$law" = hertz_mindlin ]; then
  "$repose" export lammps "$source/designs/quick.toml" "${small[@]}" --set material.hamaker=0 \
    --set material.contact_law=hertz_mindlin --set material.mass_model=sphere \
    --set material.youngs_modulus=1e5 --set material.impact_speed=0.6 --out "$work/deck"
  grep -q "pair_model string \"hertz/material" "$work/deck/in.aor"
elif [ "$law" = space ]; then
  "$repose" export lammps "$source/designs/quick3d.toml" --set test.cylinder_diameter=9e-3 \
    --set test.fill_height=10e-3 --set test.plate_width=24e-3 --set psd.min=0.8e-3 \
    --out "$work/deck"
  grep -q "^dimension 3" "$work/deck/in.aor"
else
  "$repose" export lammps "$source/bench/peers/aor_validation.toml" "${small[@]}" --out "$work/deck"
fi
(cd "$work/deck" && lmp -in in.aor -log log.lammps > /dev/null)
grep -q "lift ended" "$work/deck/log.lammps"
out=$("$repose" measure aor --dump "$work/deck/final.dump" --config "$work/deck/config.toml")
echo "$out"
if [ "$law" = space ] && [ "$(echo "$out" | grep -c '^  direction ')" != 3 ]; then
  echo "the cone must be measured in three directions"
  exit 1
fi
# Frictional disks with rolling resistance 0.5 stand in a heap, not a layer: a normal heap of at
# least 15 degrees (the 32 LAMMPS runs of docs/validation.md range from 21 to 42 degrees).
angle=$(echo "$out" | sed -nE 's/^AOR ([0-9.]+) deg.*/\1/p')
if [ -z "$angle" ] || echo "$out" | grep -q "heap is flat"; then
  echo "no normal heap measured"
  exit 1
fi
if ! awk -v a="$angle" 'BEGIN { exit !(a >= 15 && a <= 50) }'; then
  echo "angle $angle deg out of 15-50"
  exit 1
fi
