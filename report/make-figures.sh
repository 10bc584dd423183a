#!/usr/bin/env bash
# Regenerates every figure and measurement of the report (report/README.md):
#   report/figures/*.png   renders made by the engine headlessly, plots drawn by report/tools/
#   report/data/*          measured numbers (indexed vs triangle list, benchmarks, conformance)
#   report/scenes/*.xml    the small scenes the renders come from (written by this script)
#
# Usage: report/make-figures.sh [--bench] [build-folder]      (default build folder: build)
#   --bench   also re-run the benchmarks (minutes) instead of plotting report/data's saved runs.
# Builds what it needs first (ninja, at most $JOBS jobs, default 2). The staff's scenes are read
# from ../shared/official beside the checkout (as the conformance tests do); where that folder is
# absent, their figures are skipped, saying so. Figures never contain the staff's screenshots:
# the side-by-side comparisons are written only to <build>/report-work/side-by-side/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bench=0
if [ "${1:-}" = "--bench" ]; then bench=1; shift; fi
build=$(cd "$root" && mkdir -p "${1:-build}" && cd "${1:-build}" && pwd)
official=${CG_OFFICIAL_DIR:-$root/../shared/official}
jobs=${JOBS:-2}

figures=$root/report/figures
data=$root/report/data
scenes=$root/report/scenes
work=$build/report-work
mkdir -p "$figures" "$data" "$scenes" "$work"

say() { echo "make-figures: $*"; }

# --- build ------------------------------------------------------------------------------------
if [ ! -f "$build/build.ninja" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
targets="generator engine example_models"
[ $bench = 1 ] && targets="$targets bench_render_bench in_turn course_writer raw_write"
[ -d "$official" ] && targets="$targets conformance_tests"
# shellcheck disable=SC2086
ninja -C "$build" -j"$jobs" $targets >/dev/null
gen=$build/generator/generator
engine=$build/engine/engine
figtool=$build/report-tools/figtool
mkdir -p "$build/report-tools"
if [ ! -x "$figtool" ] || [ "$root/report/tools/figtool.cpp" -nt "$figtool" ]; then
  "${CXX:-c++}" -O2 -std=c++17 -w "$root/report/tools/figtool.cpp" -o "$figtool" -lm
fi

# render SCENE OUT.png [engine options...]: headless, from the work folder (where the models are).
render() {
  local scene=$1 out=$2
  shift 2
  (cd "$work" && "$engine" "$scene" --headless --output "$out" "$@" >/dev/null)
}

# --- models -----------------------------------------------------------------------------------
cd "$work"
primitives=(
  "plane|plane 2 4"
  "box|box 2 3"
  "sphere|sphere 1 16 12"
  "cone|cone 1 2 16 4"
  "cylinder|cylinder 1 2 16 3"
  "torus|torus 1 0.35 24 12"
  "ring|ring 0.6 1 32"
)
for p in "${primitives[@]}"; do
  name=${p%%|*}
  # shellcheck disable=SC2086
  "$gen" --indexed ${p#*|} "$name.3d" >/dev/null
done
for level in 1 2 4 10 20; do
  "$gen" patch "$root/examples/teapot.patch" $level "teapot_$level.3d" >/dev/null
done
"$gen" --indexed cone 0.2 0.9 12 1 marker_cone.3d >/dev/null
"$gen" --indexed cylinder 0.05 0.8 8 1 marker_rod.3d >/dev/null
"$gen" --indexed sphere 1 32 16 tex_sphere.3d >/dev/null
"$gen" --indexed sphere 1 12 8 ball.3d >/dev/null
"$figtool" checker uv.png
cp "$build/examples/earth.png" earth.png

# --- scenes -----------------------------------------------------------------------------------
# lit_scene NAME MODEL "CAMX CAMY CAMZ" "LOOKX LOOKY LOOKZ" [TRANSFORM-XML]
lit_scene() {
  local name=$1 model=$2 transform=${5:-}
  read -r px py pz <<<"$3"
  read -r lx ly lz <<<"$4"
  cat >"$scenes/$name.xml" <<EOF
<!-- Written by report/make-figures.sh. -->
<world>
    <window width="256" height="256" />
    <camera>
        <position x="$px" y="$py" z="$pz" />
        <lookAt x="$lx" y="$ly" z="$lz" />
        <up x="0" y="1" z="0" />
        <projection fov="45" near="0.1" far="100" />
    </camera>
    <lights>
        <light type="directional" dirx="0.5" diry="1" dirz="0.8" />
    </lights>
    <group>
        <transform>$transform</transform>
        <models>
            <model file="$model">
                <color>
                    <diffuse R="110" G="160" B="230" />
                    <ambient R="25" G="30" B="45" />
                    <specular R="140" G="140" B="140" />
                    <shininess value="40" />
                </color>
            </model>
        </models>
    </group>
</world>
EOF
}
lit_scene plane plane.3d "2.2 2.4 3" "0 -0.2 0"
lit_scene box box.3d "3 2.4 3.6" "0 0 0"
lit_scene sphere sphere.3d "3 2.4 3.6" "0 0 0"
lit_scene cone cone.3d "3 2.8 3.6" "0 0.9 0"
lit_scene cylinder cylinder.3d "3 2.4 3.6" "0 0 0"
lit_scene torus torus.3d "2.6 2.8 3.2" "0 -0.1 0"
lit_scene ring ring.3d "1.6 2.2 2.2" "0 -0.1 0"
for level in 1 2 4 10 20; do
  lit_scene "teapot_$level" "teapot_$level.3d" "5.5 5 7.5" "0 1.2 0" \
    '<rotate angle="-90" x="1" y="0" z="0" />'
done

# The path figures: eight copies of one aligned Catmull-Rom path; copy k has period 8/k s, so at
# t = 1 s copy k is k/8 of a lap along. Each copy carries its frame: a red cone along the model's
# X (the tangent), a green rod along Y (the carried up), a blue rod along Z.
# path_frames_scene OUT.xml "CAMX CAMY CAMZ" "LOOKX LOOKY LOOKZ" MARKER-SCALE POINT-XML
path_frames_scene() {
  local out=$1 size=$4 points=$5
  read -r px py pz <<<"$2"
  read -r lx ly lz <<<"$3"
  {
    cat <<EOF
<!-- Written by report/make-figures.sh. Render at t = 1 with curves drawn. -->
<world>
    <window width="512" height="384" />
    <camera>
        <position x="$px" y="$py" z="$pz" />
        <lookAt x="$lx" y="$ly" z="$lz" />
        <up x="0" y="1" z="0" />
        <projection fov="50" near="0.1" far="100" />
    </camera>
    <group>
EOF
    for k in 1 2 3 4 5 6 7 8; do
      period=$(awk -v k=$k 'BEGIN { printf "%g", 8 / k }')
      cat <<EOF
        <group>
            <transform>
                <translate time="$period" align="true">$points
                </translate>
                <scale x="$size" y="$size" z="$size" />
            </transform>
            <group>
                <transform><rotate angle="-90" x="0" y="0" z="1" /></transform>
                <models><model file="marker_cone.3d"><color><diffuse R="255" G="70" B="60" /></color></model></models>
            </group>
            <group>
                <transform><translate x="0" y="0.4" z="0" /></transform>
                <models><model file="marker_rod.3d"><color><diffuse R="80" G="230" B="80" /></color></model></models>
            </group>
            <group>
                <transform><translate x="0" y="0" z="0.4" /><rotate angle="90" x="1" y="0" z="0" /></transform>
                <models><model file="marker_rod.3d"><color><diffuse R="90" G="140" B="255" /></color></model></models>
            </group>
        </group>
EOF
    done
    cat <<'EOF'
    </group>
</world>
EOF
  } >"$out"
}
path_frames_scene "$scenes/path_frames.xml" "1.5 5.5 6.5" "0 -0.2 0" 1 '
                    <point x="4" y="0" z="0" />
                    <point x="1.5" y="1.5" z="3" />
                    <point x="-2" y="0" z="3" />
                    <point x="-4" y="-1" z="0" />
                    <point x="-1.5" y="0.5" z="-3" />
                    <point x="2" y="-1.5" z="-3" />'
# The loop of the staff's test_3_1 (its four points), seen from the direction of its camera.
path_frames_scene "$scenes/path_frames_test_3_1.xml" "12 19 10" "0 4.5 0" 2 '
                    <point x="0" y="0" z="4" />
                    <point x="4" y="0" z="0" />
                    <point x="0" y="0" z="-4" />
                    <point x="-4" y="10" z="0" />'

# Framing a file without <camera>: an old-dialect solar system (a wide orbit with a moon around
# its planet, an eccentric aligned comet), drawn at four times by the camera the loader made.
cat >"$scenes/no_camera.xml" <<'EOF'
<!-- Written by report/make-figures.sh. The old dialect: no camera; the engine frames it. -->
<scene>
    <group><models><model file="ball.3d" /></models></group>
    <group>
        <translate time="40">
            <point X="12" Y="0" Z="0" /><point X="0" Y="0" Z="12" /><point X="-12" Y="0" Z="0" /><point X="0" Y="0" Z="-12" />
        </translate>
        <rotate time="3" axisX="0.2" axisY="1" axisZ="0" />
        <scale X="0.6" Y="0.6" Z="0.6" />
        <models><model file="ball.3d" /></models>
        <group>
            <rotate time="5" axisY="1" />
            <translate X="3" />
            <scale X="0.3" Y="0.3" Z="0.3" />
            <models><model file="ball.3d" /></models>
        </group>
    </group>
    <group>
        <translate time="90" align="true">
            <point X="20" Y="2" Z="0" /><point X="0" Y="4" Z="6" /><point X="-8" Y="0" Z="0" /><point X="0" Y="-3" Z="-6" />
        </translate>
        <scale X="0.5" Y="0.5" Z="2" />
        <models><model file="ball.3d" /></models>
    </group>
</scene>
EOF

# Texture mappings: a (u, v) test image on each kind of surface; the Earth on a sphere.
cat >"$scenes/textures.xml" <<'EOF'
<!-- Written by report/make-figures.sh. uv.png: red grows with u, green with v; the top row is v = 1.
     The first sphere is turned 180 degrees so that its u = 0.5 meridian faces the camera. -->
<world>
    <window width="512" height="256" />
    <camera>
        <position x="0" y="2.6" z="8.4" />
        <lookAt x="0" y="0" z="0" />
        <up x="0" y="1" z="0" />
        <projection fov="40" near="0.1" far="100" />
    </camera>
    <lights>
        <light type="directional" dirx="0.3" diry="0.6" dirz="1" />
    </lights>
    <group>
        <group>
            <transform><translate x="-4.2" y="0" z="0" /><rotate angle="20" x="0" y="1" z="0" /></transform>
            <models><model file="box.3d"><texture file="uv.png" /><color><diffuse R="255" G="255" B="255" /><ambient R="70" G="70" B="70" /></color></model></models>
        </group>
        <group>
            <transform><translate x="-1.4" y="0" z="0" /><rotate angle="180" x="0" y="1" z="0" /></transform>
            <models><model file="tex_sphere.3d"><texture file="uv.png" /><color><diffuse R="255" G="255" B="255" /><ambient R="70" G="70" B="70" /></color></model></models>
        </group>
        <group>
            <transform><translate x="1.4" y="0" z="0" /></transform>
            <models><model file="tex_sphere.3d"><texture file="earth.png" /><color><diffuse R="255" G="255" B="255" /><ambient R="70" G="70" B="70" /></color></model></models>
        </group>
        <group>
            <transform><translate x="4.2" y="0" z="0" /><rotate angle="50" x="1" y="0" z="0" /></transform>
            <models><model file="torus.3d"><texture file="uv.png" /><color><diffuse R="255" G="255" B="255" /><ambient R="70" G="70" B="70" /></color></model></models>
        </group>
    </group>
</world>
EOF

# --- renders ----------------------------------------------------------------------------------
tmp=$work/frames
mkdir -p "$tmp"
for p in "${primitives[@]}"; do
  name=${p%%|*}
  render "$scenes/$name.xml" "$tmp/$name-lit.png"
  render "$scenes/$name.xml" "$tmp/$name-wire.png" --wireframe --no-lighting
  "$figtool" montage "$figures/primitive-$name.png" 2 "${p#*|} (lit)" "$tmp/$name-lit.png" \
    "wireframe" "$tmp/$name-wire.png"
done
for level in 1 2 4 10 20; do
  render "$scenes/teapot_$level.xml" "$tmp/teapot_$level-lit.png"
  render "$scenes/teapot_$level.xml" "$tmp/teapot_$level-wire.png" --wireframe --no-lighting
  "$figtool" montage "$figures/teapot-$level.png" 2 "patch teapot.patch $level (lit)" \
    "$tmp/teapot_$level-lit.png" "wireframe" "$tmp/teapot_$level-wire.png"
done
render "$scenes/path_frames.xml" "$figures/path-frames.png" --time 1 --curves
render "$scenes/path_frames_test_3_1.xml" "$figures/path-frames-test-3-1.png" --time 1 --curves --axes
render "$scenes/textures.xml" "$figures/textures.png"
for t in 0 10 20 30; do
  render "$scenes/no_camera.xml" "$tmp/no_camera_$t.png" --size 256x256 --time "$t" --curves --axes
done
"$figtool" montage "$figures/no-camera-framing.png" 4 "t = 0 s" "$tmp/no_camera_0.png" "t = 10 s" \
  "$tmp/no_camera_10.png" "t = 20 s" "$tmp/no_camera_20.png" "t = 30 s" "$tmp/no_camera_30.png"
cp uv.png "$figures/uv-test-image.png"

# The solar system, from the folder where the build put its models and textures.
(cd "$build/examples" && "$engine" "$root/examples/solar.xml" --headless --size 512x384 --time 6 \
  --output "$figures/solar.png" >/dev/null)
(cd "$build/examples" && "$engine" "$root/examples/solar.xml" --headless --size 256x192 --time 2 \
  --curves --output "$tmp/solar-a.png" >/dev/null)
(cd "$build/examples" && "$engine" "$root/examples/solar.xml" --headless --size 256x192 --time 12 \
  --curves --output "$tmp/solar-b.png" >/dev/null)
"$figtool" montage "$figures/solar-times.png" 2 "t = 2 s (--curves)" "$tmp/solar-a.png" \
  "t = 12 s (--curves)" "$tmp/solar-b.png"

# --- indexed vs triangle list -----------------------------------------------------------------
# For each mesh: the indexed file the generator writes, and the same triangles as a triangle list.
# The list is what `generator` writes without --indexed; for the teapot (always written indexed)
# it is made from the indexed file by writing every triangle's three vertex lines, which is the
# generator's own list writer's output (checked below on the primitives: byte for byte).
expand() {  # indexed .3d -> triangle-list .3d, on stdout
  awk 'NR == 1 { n = $4; sub("vertices=", "", n); t = $5; sub("triangles=", "", t);
                 attrs = $6; printf "#cg3d version=1 layout=triangles vertices=%d triangles=%d %s\n", 3 * t, t, attrs; next }
       NR <= n + 1 { v[NR - 2] = $0; next }
       { print v[$1]; print v[$2]; print v[$3] }' "$1"
}
rows=(
  "plane 2 3" "box 2 3" "sphere 1 10 10" "cone 1 2 4 3"
  "sphere 1 32 24" "cylinder 1 2 32 4" "torus 1 0.3 32 16" "ring 1.3 2.3 96"
  "patch teapot.patch 10" "patch teapot.patch 20"
)
{
  echo "| model | triangles | vertices: list | vertices: indexed | file bytes: list | file bytes: indexed | file saved | GPU bytes: list | GPU bytes: indexed | GPU saved |"
  echo "|---|---|---|---|---|---|---|---|---|---|"
} >"$data/indexed.md"
printf 'Model file bytes per triangle\nbytes\ntriangle list\tindexed\n' >"$data/indexed-files.tsv"
for r in "${rows[@]}"; do
  args=${r/teapot.patch/$root/examples/teapot.patch}
  # shellcheck disable=SC2086
  "$gen" --indexed $args m.3d >/dev/null
  expand m.3d.indexed >m-expanded.3d
  case $r in
    patch*) ;;
    *)  # shellcheck disable=SC2086
        "$gen" $args m.3d >/dev/null
        cmp -s m.3d m-expanded.3d || { say "expanded list differs from the generator's for $r"; exit 1; } ;;
  esac
  header=$(head -1 m.3d.indexed)
  v=$(echo "$header" | sed 's/.*vertices=\([0-9]*\).*/\1/')
  t=$(echo "$header" | sed 's/.*triangles=\([0-9]*\).*/\1/')
  list_bytes=$(stat -c %s m-expanded.3d)
  indexed_bytes=$(stat -c %s m.3d.indexed)
  # In GPU memory a vertex is 32 bytes (3 + 3 + 2 floats, cg::Vertex), an index 4.
  awk -v r="$r" -v v="$v" -v t="$t" -v lb="$list_bytes" -v ib="$indexed_bytes" 'BEGIN {
    lg = 3 * t * 32; ig = v * 32 + 3 * t * 4
    printf "| `%s` | %d | %d | %d | %d | %d | %.0f%% | %d | %d | %.0f%% |\n", r, t, 3 * t, v, lb, ib,
           100 * (1 - ib / lb), lg, ig, 100 * (1 - ig / lg) }' >>"$data/indexed.md"
  awk -v r="$r" -v t="$t" -v lb="$list_bytes" -v ib="$indexed_bytes" 'BEGIN { printf "%s\t%.1f\t%.1f\n", r, lb / t, ib / t }' \
    >>"$data/indexed-files.tsv"
done
rm -f m.3d m.3d.indexed m-expanded.3d
"$figtool" bars "$figures/indexed-files.png" "$data/indexed-files.tsv"

# --- benchmarks -------------------------------------------------------------------------------
if [ $bench = 1 ]; then
  say "running the benchmarks (minutes; timings are noisy on a busy machine)"
  bash "$root/bench/generator_bench.sh" "$build" >"$data/bench-generator.md"
  "$build/bench/bench_render_bench" >"$data/bench-render.txt"
fi
if [ -f "$data/bench-render.txt" ]; then
  # The first table of bench_render_bench: engine over bare, the median of runs in turn.
  printf 'Frame time, engine / bare GL\ntime / bare (1 = the floor)\nengine / bare\n' \
    >"$data/bench-render.tsv"
  awk -F'|' 'NF >= 12 && /^\| [a-z]/ && $2 !~ /case/ { c = $2; gsub(/ /, "", c); split($7, r, " "); printf "%s\t%s\n", c, r[1] }' \
    "$data/bench-render.txt" >>"$data/bench-render.tsv"
  "$figtool" bars "$figures/bench-render.png" "$data/bench-render.tsv"
else
  say "no report/data/bench-render.txt: run with --bench to measure; render plot skipped"
fi
# The generator's figures: the project's recorded ones (bench/results/generator.md) when present,
# else this script's own --bench run: how many times the course writer's time the generator's is.
gen_results=$root/bench/results/generator.md
[ -f "$gen_results" ] || gen_results=$data/bench-generator.md
if [ -f "$gen_results" ]; then
  printf 'Course writer / generator\ncourse writer time / generator time\nspeed-up\n' \
    >"$data/bench-generator.tsv"
  awk -F'|' '/^### `generator / { c = $0; sub(/^### `generator /, "", c); sub(/`.*/, "", c) }
             /^\| course \|/ && c != "" { split($7, r, " "); printf "%s\t%s\n", c, r[1]; c = "" }' \
    "$gen_results" >>"$data/bench-generator.tsv"
  "$figtool" bars "$figures/bench-generator.png" "$data/bench-generator.tsv"
else
  say "no generator benchmark figures: run with --bench to measure; generator plot skipped"
fi

# --- the staff's scenes -----------------------------------------------------------------------
if [ ! -d "$official/phase_1" ]; then
  say "no staff scenes at $official: their figures are skipped (the committed ones stay)"
else
  staff=$work/official
  mkdir -p "$staff" "$work/side-by-side"
  cd "$staff"
  "$gen" cone 1 2 4 3 cone_1_2_4_3.3d >/dev/null
  "$gen" sphere 1 10 10 sphere_1_10_10.3d >/dev/null
  "$gen" sphere 1 8 8 sphere_1_8_8.3d >/dev/null
  "$gen" box 2 3 box_2_3.3d >/dev/null
  "$gen" plane 2 3 plane_2_3.3d >/dev/null
  "$gen" patch "$official/phase_3/teapot.patch" 10 bezier_10.3d >/dev/null
  cp "$official"/phase_4/*.jpg .
  # The conformance scores (the test prints its table); test_3_1 is drawn at its best time.
  best=0
  if "$build/tests/conformance_tests" >"$work/conformance.log" 2>&1; then
    awk '/^scene +precision/,0' "$work/conformance.log" | grep -v '^\[' >"$data/conformance.txt"
    best=$(sed -n 's/.*best t = \([0-9.]*\) s.*/\1/p' "$data/conformance.txt")
  else
    say "conformance_tests failed; see $work/conformance.log"
  fi
  for phase in 1 2 3 4; do
    cells=()
    for xml in "$official/phase_$phase"/test_*.xml; do
      name=$(basename "$xml" .xml)
      cp "$xml" .
      opts=(--wireframe --axes)
      [ "$phase" = 3 ] && opts+=(--curves)
      [ "$phase" = 4 ] && opts=(--axes)
      t=0
      [ "$name" = test_3_1 ] && t=${best:-0}
      (cd "$staff" && "$engine" "$name.xml" --headless --size 168x168 --time "$t" "${opts[@]}" \
        --output "$tmp/$name.png" >/dev/null 2>&1)
      label=$name
      [ "$name" = test_3_1 ] && label="$name, t = $t s"
      cells+=("$label" "$tmp/$name.png")
      # Local only (never committed): ours beside the staff's screenshot, cropped to its drawing area.
      (cd "$staff" && "$engine" "$name.xml" --headless --size 256x256 --time "$t" "${opts[@]}" \
        --output "$tmp/$name-256.png" >/dev/null 2>&1)
      shot=
      for f in "$official/phase_$phase/$name.png" "$official/phase_$phase/${name#test_}.png"; do
        [ -f "$f" ] && shot=$f && break
      done
      if [ -n "$shot" ]; then
        "$figtool" crop "$shot" "$tmp/$name-staff.png" 1 31 512 512
        "$figtool" montage "$work/side-by-side/$name.png" 2 "ours" "$tmp/$name-256.png" \
          "staff (cropped, scaled)" "$tmp/$name-staff.png"
      fi
    done
    "$figtool" montage "$figures/staff-phase-$phase.png" 3 "${cells[@]}"
  done
  say "ours beside the staff's screenshots (local only): $work/side-by-side/"

  # --- the staff's recording of test_3_1: how far its teapot rolls, against ours ----------------
  # test_3_1.mp4 is 960x540 at 30 fps, 6.4 s of a full-screen window whose drawing area is the
  # 937x534 at (23, 6) (the axes cross at its centre). Its scene time is found by matching our
  # render of the first frame over the scene's 30 s cycle; then, at 13 frames half a second
  # apart, the roll that matches best: our teapot turned by PHI about its tangent (a rotate about
  # X right after the aligned translate), PHI in 3-degree steps. Only numbers are kept.
  video=$official/phase_3/test_3_1.mp4
  if ! command -v ffmpeg >/dev/null || [ ! -f "$video" ]; then
    say "no ffmpeg or no test_3_1.mp4: the staff recording's roll is not measured (data/staff-video-roll.tsv stays)"
  else
    rec=$work/recording
    rm -rf "$rec" && mkdir -p "$rec"
    for i in $(seq 0 12); do
      ffmpeg -loglevel error -y -i "$video" -vf "select=eq(n\,$((15 * i)))" -vframes 1 "$rec/video_$i.png"
    done
    area=(23 6 937 534)
    shoot() {  # SCENE OUT T FRAMES FPS
      "$engine" "$1" --headless --size 937x534 --wireframe --axes --curves --time "$3" --frames "$4" --fps "$5" \
        --output "$2" >/dev/null
    }
    best_of() { sort -k2 -n -r | head -1 | cut -d' ' -f1; }  # the render with the highest F
    shoot test_3_1.xml "$rec/coarse.png" 0 300 10
    k=$("$figtool" wirescore "$rec/video_0.png" "${area[@]}" "$rec"/coarse_*.png | best_of | sed 's/.*_0*\([0-9][0-9]*\)\.png/\1/')
    start=$(awk -v k="${k:-0}" 'BEGIN { printf "%.2f", k / 10 - 0.1 }')
    shoot test_3_1.xml "$rec/fine.png" "$start" 11 50
    k=$("$figtool" wirescore "$rec/video_0.png" "${area[@]}" "$rec"/fine_*.png | best_of | sed 's/.*_0*\([0-9][0-9]*\)\.png/\1/')
    t0=$(awk -v s="$start" -v k="${k:-0}" 'BEGIN { printf "%.2f", s + k / 50 }')
    for phi in $(seq -45 3 45); do
      sed "s#</translate>#</translate><rotate angle=\"$phi\" x=\"1\" y=\"0\" z=\"0\" />#" test_3_1.xml >"roll_$phi.xml"
      shoot "roll_$phi.xml" "$rec/roll_$phi.png" "$t0" 13 2
      rm -f "roll_$phi.xml"
    done
    roll=$build/report-tools/roll
    "${CXX:-c++}" -O2 -std=c++20 -w -I"$root/engine" -I"$root/common/include" "$root/report/tools/roll.cpp" \
      "$root/engine/anim/path_frames.cpp" "$root/common/src/catmull_rom.cpp" -o "$roll"
    period=$(sed -n 's/.*<translate time *= *"\([^"]*\)".*/\1/p' test_3_1.xml | head -1)
    points=$(sed -n 's/.*<point x *= *"\([^"]*\)" *y *= *"\([^"]*\)" *z *= *"\([^"]*\)".*/\1,\2,\3/p' test_3_1.xml | tr '\n' ' ')
    {
      echo "# The staff's recording of test_3_1 (test_3_1.mp4) against our render, written by make-figures.sh."
      echo "# Columns: recording s, scene s (matched), lap fraction, ours against a level frame (deg),"
      echo "# the staff's against ours (deg: the turn about the tangent that matches best), the staff's against a level frame (deg)."
      for i in $(seq 0 12); do
        ii=$(printf %04d "$i")
        phi=$("$figtool" wirescore "$rec/video_$i.png" "${area[@]}" "$rec"/roll_*_"$ii".png | best_of |
              sed 's/.*roll_\(-*[0-9]*\)_.*/\1/')
        t=$(awk -v a="$t0" -v i="$i" 'BEGIN { printf "%.2f", a + i / 2 }')
        # shellcheck disable=SC2086
        read -r _ f ours < <("$roll" "$period" $points -- "$t")
        awk -v v="$i" -v t="$t" -v f="$f" -v o="$ours" -v p="$phi" \
          'BEGIN { printf "%.1f\t%s\t%s\t%s\t%d\t%.0f\n", v / 2, t, f, o, p, o + p }'
      done
    } >"$data/staff-video-roll.tsv"
    say "the staff recording's roll: report/data/staff-video-roll.tsv (scene time of its first frame $t0 s)"
  fi
fi

say "figures in report/figures, numbers in report/data"
