#!/bin/sh
# The error of the raster path's reflections against the ray-traced reference,
# as a Markdown table: for each of the project's scenes, each way of
# reflecting (live cube probes or the static environment alone, with GGX or box
# mip levels), the MAE, RMSE and PSNR of its image against
# `reflect-render --raytrace` of the same view, and the render's time.
#
#   scripts/reflection-error-table.sh [BUILD_DIR] [SPP]
#
# BUILD_DIR defaults to build, SPP (the reference's samples per pixel) to 64.
# Images go to $TMPDIR/reflection-errors (default /tmp/...).
set -eu
cd "$(dirname "$0")/.."
build=${1:-build}
spp=${2:-64}
render="$build/bin/reflect-render"
out="${TMPDIR:-/tmp}/reflection-errors"
mkdir -p "$out"
size="--width 640 --height 360"

# scene name, then its reflect-render arguments
scenes="default|
walker|scenes/walker/walker.gltf --time 2.25"

printf '| scene | reflections | MAE | RMSE | PSNR (dB) | render (ms) |\n|---|---|---|---|---|---|\n'
echo "$scenes" | while IFS='|' read -r name arguments; do
    # shellcheck disable=SC2086
    "$render" $arguments $size --raytrace --spp "$spp" -o "$out/$name-reference.png" >/dev/null
    for way in "live probes, GGX levels|" "live probes, box levels|--mip-filter box" \
               "static environment, GGX levels|--no-reflections" \
               "static environment, box levels|--no-reflections --mip-filter box"; do
        label=${way%%|*}
        options=${way#*|}
        image="$out/$name-$(echo "$label" | tr -c 'a-zA-Z0-9\n' '-').png"
        # shellcheck disable=SC2086
        report=$("$render" $arguments $size $options -o "$image" --reference "$out/$name-reference.png" \
                 --reference-threshold 255)
        total=$(echo "$report" | sed -n 's/.*total \([0-9]*\) ms.*/\1/p')
        measures=$(echo "$report" | sed -n 's/^reference [^:]*: MAE \([0-9.]*\), RMSE \([0-9.]*\), PSNR \([0-9.inf]*\) dB.*/\1 | \2 | \3/p')
        printf '| %s | %s | %s | %s |\n' "$name" "$label" "$measures" "$total"
    done
done
