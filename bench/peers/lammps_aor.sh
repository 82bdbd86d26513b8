#!/usr/bin/env bash
# The LAMMPS cross-validation of the AOR test (docs/validation.md): for each rolling resistance
# MU_R and seed 1..SEEDS, the same configuration (bench/peers/aor_validation.toml, or $CONFIG) runs
# in Repose (repose aor) and in LAMMPS (repose export lammps -> lmp -> repose measure aor --dump),
# one after the other on one core each; both heaps are measured by Repose's contour method. Prints
# per MU_R each code's mean AOR and standard deviation over the seeds and the difference of the
# means (LAMMPS - Repose) with its standard error, sqrt(sd_R^2 / n + sd_L^2 / n), and, as both
# codes start from the same fill for a seed, the standard error of the mean paired difference.
# Needs Debian's lammps package (apt-get install lammps) and build/study/repose.
#
#   bash bench/peers/lammps_aor.sh SEEDS [MU_R ...]     # default MU_R: 0.2 0.5
#   CONFIG=designs/quick3d.toml OUT=results/lammps_aor3d bash bench/peers/lammps_aor.sh 4 0.1 0.6
#
# A 3D configuration (test.dimensions = 3) runs the same way: spheres in the tube on the round
# plate in both codes, each cone measured in measure.directions planes and by the cone fit
# (pairs.csv then adds both codes' cone_aor_deg). Both codes run on core $CORE (default 0).
#
# Every run is kept in $OUT (default results/lammps_aor/): mu_<MU_R>/seed_<N>/{repose,lammps};
# pairs.csv lists each pair's angles and wall times (Repose's run; LAMMPS's export, run and
# measurement), throughput.csv each pair's particle-steps per second in both codes. A pair whose
# run failed stops the script; a pair that ran before (its mu_<MU_R>/seed_<N>/pair.csv exists) is
# kept, so that more seeds add to the earlier ones.
set -euo pipefail
cd "$(dirname "$0")/../.."
seeds=${1:?usage: lammps_aor.sh SEEDS [MU_R ...]}
shift
mu_values=("$@")
[ ${#mu_values[@]} -gt 0 ] || mu_values=(0.2 0.5)
config=${CONFIG:-bench/peers/aor_validation.toml}
out=${OUT:-results/lammps_aor}
repose=${REPOSE:-build/study/repose}
core=${CORE:-0}
command -v lmp > /dev/null || { echo "LAMMPS (lmp) not found: apt-get install lammps" >&2; exit 2; }
[ -x "$repose" ] || { echo "$repose not found: build it first (cmake --build build)" >&2; exit 2; }
mkdir -p "$out"
# The pairs kept in $out must be of this configuration.
if [ -f "$out/config.txt" ] && [ "$(cat "$out/config.txt")" != "$config" ]; then
  echo "$out holds pairs of $(cat "$out/config.txt"), not $config: use another OUT" >&2
  exit 2
fi
echo "$config" > "$out/config.txt"
pairs=$out/pairs.csv
echo "mu_r,seed,repose_aor_deg,lammps_aor_deg,repose_wall_s,lammps_wall_s,repose_cone_aor_deg,lammps_cone_aor_deg" > "$pairs"

# The column named $2 (default aor_mean_deg) of a result.csv; empty where it has none (2D: no cone).
# A pair without both cones (2D, or kept from before the cone columns) is left out of the cone
# table, whose n may then be smaller than the AOR table's.
aor_of() { awk -F, -v name="${2:-aor_mean_deg}" 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == name) c = i }
                    NR == 2 && c { print $c }' "$1"; }

for mu in "${mu_values[@]}"; do
  for seed in $(seq "$seeds"); do
    dir=$out/mu_$mu/seed_$seed
    if [ -f "$dir/pair.csv" ]; then  # this pair ran before (the runs are deterministic): kept
      cat "$dir/pair.csv" >> "$pairs"
      echo "mu_r $mu seed $seed: kept from $dir/pair.csv"
      continue
    fi
    sets=(--set "material.rolling_resistance=$mu" --set "material.wall_rolling_resistance=$mu")
    mkdir -p "$dir"
    start=$(date +%s.%N)
    taskset -c "$core" "$repose" aor "$config" "${sets[@]}" --seed "$seed" --out "$dir/repose" --quiet \
      --threads 1 --force > /dev/null
    mid=$(date +%s.%N)
    "$repose" export lammps "$config" "${sets[@]}" --seed "$seed" --out "$dir/lammps" \
      > /dev/null 2> "$dir/export_warnings.txt"
    (cd "$dir/lammps" && taskset -c "$core" lmp -in in.aor -log log.lammps > /dev/null)
    "$repose" measure aor --dump "$dir/lammps/final.dump" --config "$dir/lammps/config.toml" \
      --out "$dir/lammps" > /dev/null
    end=$(date +%s.%N)
    r=$(aor_of "$dir/repose/result.csv")
    l=$(aor_of "$dir/lammps/result.csv")
    times=$(awk -v a="$start" -v b="$mid" -v c="$end" 'BEGIN { printf "%.1f,%.1f", b - a, c - b }')
    rc=$(aor_of "$dir/repose/result.csv" cone_aor_deg)
    lc=$(aor_of "$dir/lammps/result.csv" cone_aor_deg)
    echo "$mu,$seed,$r,$l,$times,$rc,$lc" > "$dir/pair.csv"
    cat "$dir/pair.csv" >> "$pairs"
    printf 'mu_r %s seed %s: Repose %.2f deg, LAMMPS %.2f deg\n' "$mu" "$seed" "$r" "$l"
  done
done

# Throughput on the same test: Repose's steps x particles generated / its whole run's wall time
# (the fill and measurement included; the rest phase counted with the particles the plate later
# lost), LAMMPS's sum over its runs of steps x atoms / their loop times.
throughput=$out/throughput.csv
echo "mu_r,seed,repose_particle_steps_per_s,lammps_particle_steps_per_s,ratio" > "$throughput"
for mu in "${mu_values[@]}"; do
  for seed in $(seq "$seeds"); do
    dir=$out/mu_$mu/seed_$seed
    r=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) h[$i] = i }
                 NR == 2 { printf "%.4g", $h["steps"] * $h["particles_generated"] / $h["wall_time_s"] }' \
          "$dir/repose/result.csv")
    l=$(awk '/^Loop time/ { t += $4; ps += $9 * $12 } END { printf "%.4g", ps / t }' \
          "$dir/lammps/log.lammps")
    echo "$mu,$seed,$r,$l,$(awk -v r="$r" -v l="$l" 'BEGIN { printf "%.3f", r / l }')" >> "$throughput"
  done
done
ratio=$(awk -F, 'NR > 1 { print $5 }' "$throughput" | sort -g |
        awk '{ a[NR] = $1 } END { print (NR % 2 ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2) }')
echo "throughput ($throughput): Repose / LAMMPS particle-steps per second, median of the pairs: $ratio"

echo
echo "$config, seeds 1-$seeds ($pairs):"
awk -F, 'NR > 1 { k = $1; n[k]++; r[k] += $3; rr[k] += $3 * $3; l[k] += $4; ll[k] += $4 * $4
                  d = $4 - $3; dd[k] += d; d2[k] += d * d; if (!(k in seen)) { seen[k] = 1; order[++m] = k }
                  if ($7 ~ /^[-+0-9.eE]+$/ && $8 ~ /^[-+0-9.eE]+$/) { cones = 1; nc[k]++; cr[k] += $7; crr[k] += $7 * $7; cl[k] += $8; cll[k] += $8 * $8 } }
  function sd(sum, sq, n) { return n > 1 ? sqrt((sq - sum * sum / n) / (n - 1)) : 0 }
  END {
    printf "| mu_r | n | Repose mean | Repose SD | LAMMPS mean | LAMMPS SD | LAMMPS - Repose | SE | SE (paired) |\n"
    printf "|---|---|---|---|---|---|---|---|---|\n"
    for (i = 1; i <= m; ++i) {
      k = order[i]; c = n[k]
      sr = sd(r[k], rr[k], c); sl = sd(l[k], ll[k], c); spd = sd(dd[k], d2[k], c)
      printf "| %s | %d | %.2f | %.2f | %.2f | %.2f | %+.2f | %.2f | %.2f |\n", k, c, r[k] / c, sr,
             l[k] / c, sl, (l[k] - r[k]) / c, sqrt((sr * sr + sl * sl) / c), spd / sqrt(c)
    }
    if (!cones) exit
    printf "\nThe cone fitted to the whole surface (3D):\n\n"
    printf "| mu_r | n | Repose cone mean | Repose SD | LAMMPS cone mean | LAMMPS SD | LAMMPS - Repose | SE |\n"
    printf "|---|---|---|---|---|---|---|---|\n"
    for (i = 1; i <= m; ++i) {
      k = order[i]; c = nc[k]; if (!c) continue
      sr = sd(cr[k], crr[k], c); sl = sd(cl[k], cll[k], c)
      printf "| %s | %d | %.2f | %.2f | %.2f | %.2f | %+.2f | %.2f |\n", k, c, cr[k] / c, sr,
             cl[k] / c, sl, (cl[k] - cr[k]) / c, sqrt((sr * sr + sl * sl) / c)
    }
  }' "$pairs"
