#!/bin/sh
# The error of the raster path's reflections against the ray-traced reference,
# as a Markdown table: for each of the project's scenes and each way of
# reflecting (live cube probes projected onto their box or read from their
# centre, sphere or paraboloid maps instead of cubes, paraboloids resampled
# from the cube or drawn directly, or the static environment alone, with GGX
# or box mip levels), the
# MAE, RMSE and PSNR of its image against `reflect-render --raytrace` of the
# same view, the probes' GPU time and memory, and the render's time.
#
#   scripts/reflection-error-table.sh [BUILD_DIR] [SPP]
#
# BUILD_DIR defaults to build, SPP (the reference's samples per pixel) to 64.
# Images, and a heat map of each one's difference, go to
# $TMPDIR/reflection-errors (default /tmp/...); crops/ there holds, for each
# scene and the probes with and without their box, the part of the image
# where the difference shows beside the reference's and the heat map.
set -eu
cd "$(dirname "$0")/.."
build=${1:-build}
spp=${2:-64}
render="$build/bin/reflect-render"
compare="$build/bin/reflect-compare"
rooms="$build/share/reflect/scenes/reflections"
out="${TMPDIR:-/tmp}/reflection-errors"
mkdir -p "$out/crops"
size="--width 640 --height 360"

# scene name, the region to crop (X,Y,W,H; none: no crop), its reflect-render arguments
scenes="default|240,150,160,150|
walker|none|scenes/walker/walker.gltf --time 2.25
mirror room|260,90,180,160|$rooms/mirror_room.gltf
facing mirrors|190,95,210,160|$rooms/facing_mirrors.gltf
concave mirror|190,35,270,260|$rooms/concave_mirror.gltf
rough spheres|20,125,600,115|$rooms/rough_spheres.gltf"

# way of reflecting, then its options
ways="live probes, box-projected, GGX levels|
live probes from their centre, GGX levels|--probe-box none
sphere maps, box-projected, GGX levels|--env-map sphere
paraboloid maps, box-projected, GGX levels|--env-map paraboloid
paraboloid maps drawn directly, box-projected, box levels|--env-map paraboloid --paraboloid-capture warp
live probes, box-projected, box levels|--mip-filter box
static environment, GGX levels|--no-reflections
static environment, box levels|--no-reflections --mip-filter box"

printf '| scene | reflections | MAE | RMSE | PSNR (dB) | probes (ms) | probe memory (MiB) | render (ms) |\n'
printf '|---|---|---|---|---|---|---|---|\n'
echo "$scenes" | while IFS='|' read -r name region arguments; do
    file=$(echo "$name" | tr ' ' '-')
    # shellcheck disable=SC2086
    "$render" $arguments $size --raytrace --spp "$spp" -o "$out/$file-reference.png" >/dev/null
    echo "$ways" | while IFS='|' read -r label options; do
        image="$out/$file-$(echo "$label" | tr -c 'a-zA-Z0-9\n' '-').png"
        # shellcheck disable=SC2086
        report=$("$render" $arguments $size $options -o "$image" --reference "$out/$file-reference.png" \
                 --reference-threshold 255)
        "$compare" "$image" "$out/$file-reference.png" --threshold 255 --heatmap "${image%.png}.heat.png" >/dev/null
        case "$region|$label" in
            none\|*) ;;
            *"|live probes, box-projected, GGX levels" | *"|live probes from their centre, GGX levels")
                "$compare" "$image" "$out/$file-reference.png" --threshold 255 --region "$region" \
                    --side-by-side "$out/crops/$(basename "$image")" >/dev/null ;;
        esac
        total=$(echo "$report" | sed -n 's/.*total \([0-9]*\) ms.*/\1/p')
        measures=$(echo "$report" | sed -n 's/^reference [^:]*: MAE \([0-9.]*\), RMSE \([0-9.]*\), PSNR \([0-9.inf]*\) dB.*/\1 | \2 | \3/p')
        # "GPU: N probe(s) of S x S x 6 (M MiB) in T ms" (x 2 for paraboloids drawn directly)
        cost=$(echo "$report" | sed -n 's/.*GPU: [0-9]* probe(s) of .* (\([0-9.]*\) MiB) in \([0-9.]*\) ms.*/\2 | \1/p')
        [ -n "$cost" ] || cost="0 | 0"
        printf '| %s | %s | %s | %s | %s |\n' "$name" "$label" "$measures" "$cost" "$total"
    done
done
