#!/usr/bin/env bash
# Draws every kind of plot rotkit makes (plot's time series, several files, --traj; ape and
# rpe --plot and --plot-map, rpe --rpg's box plot; diff, integrate and fuse --plot) from
# samples/, and checks each SVG:
#   - valid XML (xmllint --noout);
#   - rendered to PNG by rsvg-convert, its plot area (the <rect class="plot-area">) holds at least
#     MIN pixels of every series' stroke colour (elements of class "series"), and of at least two
#     of the colour map's pieces (class "mapped") where there are any (png_colours);
#   - the same command gives the same bytes again.
# Skipped (77) when xmllint, rsvg-convert or the png_colours helper (zlib) is missing.
# Usage: check_plots.sh ROTKIT PNG_COLOURS SAMPLES_DIR [KEEP_DIR]
set -u
bin=$1
checker=$2
samples=$(cd "$3" && pwd)
keep=${4:-}
for tool in xmllint rsvg-convert; do
  if ! command -v $tool >/dev/null; then echo "SKIP: $tool is not installed"; exit 77; fi
done
if [[ ! -x $checker ]]; then echo "SKIP: no png_colours helper (zlib missing)"; exit 77; fi
export PATH="$(cd "$(dirname "$bin")" && pwd):$PATH"
export NO_COLOR=1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 2
cp "$samples/trajectory_tum.txt" "$samples/estimate_tum.txt" "$samples/gyro_log.csv" \
  "$samples/imu_log.csv" .
rotkit convert --from pose:xyzw --columns 2-8 --to euler:ZYX:deg -i trajectory_tum.txt >angles.txt
rotkit convert --from pose:xyzw --columns 2-8 --to euler:ZYX:deg -i estimate_tum.txt >angles_est.txt
declare -A commands=(
  [series]="rotkit plot --columns 2-4 gyro_log.csv -o series.svg"
  [overlay]="rotkit plot --columns 4 angles.txt angles_est.txt -o overlay.svg"
  [traj]="rotkit plot --traj trajectory_tum.txt estimate_tum.txt -o traj.svg"
  [ape]="rotkit ape --align se3 --plot ape.svg --plot-map ape_map.svg trajectory_tum.txt estimate_tum.txt"
  [rpe]="rotkit rpe --relation angle --degrees --plot rpe.svg --plot-map rpe_map.svg trajectory_tum.txt estimate_tum.txt"
  [rpg]="rotkit rpe --rpg --summary --align se3 --plot-metric yaw --plot rpg.svg trajectory_tum.txt estimate_tum.txt"
  [diff]="rotkit diff --from quat:xyzw --columns 5-8 --columns-b 5-8 --degrees --plot diff.svg trajectory_tum.txt estimate_tum.txt"
  [integrate]="rotkit integrate --time-unit ns --plot integrate.svg -i gyro_log.csv"
  [fuse]="rotkit fuse --plot fuse.svg -i imu_log.csv"
)
fail=0
checked=0
check_svg() {
  local svg=$1
  if ! xmllint --noout "$svg"; then echo "FAIL: $svg is not valid XML"; fail=1; return; fi
  if ! rsvg-convert "$svg" -o "${svg%.svg}.png"; then echo "FAIL: rsvg-convert $svg"; fail=1; return; fi
  local area=//*[local-name\(\)=\'rect\'][@class=\'plot-area\']
  local box=()
  for a in x y width height; do
    box+=("$(xmllint --xpath "string($area/@$a)" "$svg" | cut -d. -f1)")
  done
  local series mapped
  series=$(xmllint --xpath "//*[@class='series']/@stroke" "$svg" 2>/dev/null |
    grep -o '#[0-9a-f]\{6\}' | sort -u)
  mapped=$(xmllint --xpath "//*[@class='mapped']/@stroke" "$svg" 2>/dev/null |
    grep -o '#[0-9a-f]\{6\}' | sort -u)
  if [[ -z $series && -z $mapped ]]; then echo "FAIL: $svg draws no series"; fail=1; return; fi
  # Inside the frame: 2 px in from the plot area's border.
  if ! "$checker" "${svg%.svg}.png" $((box[0] + 2)) $((box[1] + 2)) $((box[2] - 4)) \
    $((box[3] - 4)) 20 $series ${mapped:+-- $mapped} >"$tmp/counts"; then
    echo "FAIL: ${svg%.svg}.png lacks a series' colour in its plot area (colour, pixels):"
    cat "$tmp/counts"
    fail=1
  fi
  checked=$((checked + 1))
}
for kind in "${!commands[@]}"; do
  cmd=${commands[$kind]}
  if ! bash -c "$cmd" >/dev/null 2>"$tmp/err"; then
    echo "FAIL: '$cmd' exits with status $?:"
    cat "$tmp/err"
    fail=1
    continue
  fi
  for svg in $(grep -o '[a-z_]*\.svg' <<<"$cmd"); do
    cp "$svg" "$svg.first"
    check_svg "$svg"
  done
  bash -c "$cmd" >/dev/null 2>&1
  for svg in $(grep -o '[a-z_]*\.svg' <<<"$cmd"); do
    cmp -s "$svg" "$svg.first" || { echo "FAIL: '$cmd' writes other bytes the second time"; fail=1; }
  done
done
[[ -n $keep ]] && mkdir -p "$keep" && cp ./*.svg ./*.png "$keep/"
[[ $fail == 0 ]] && echo "$checked plots: valid XML, rendered, every series' colour drawn"
exit $fail
