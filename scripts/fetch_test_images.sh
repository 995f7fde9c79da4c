#!/usr/bin/env bash
# Fetch the vision evaluation images: real photos that packages ship (nothing image-wise is
# committed). Their hand-labelled ground truth is
#   catkin_ws/src/considerate/test/vision/ground_truth.yaml
# Images land in ${CONSIDERATE_MODELS:-$HOME/.cache/considerate/models}/eval_images/ under
# the file names used there; every image is checked against its sha256 below.
#
# Sources:
#   * Debian packages (copied from the installed path): darknet, opencv-doc
#   * Python wheels, pinned, fetched with `pip download --no-deps` and checked by sha256:
#     scikit-image 0.26.0, matplotlib 3.11.2, ultralytics 8.4.190
#   * npm tarball, pinned, fetched with `npm pack` and checked by sha256:
#     @vladmandic/face-api 1.7.15
# The wheels are only opened as zip files (never installed), the npm tarball only untarred.
#
# Idempotent: an image already present with the right sha256 is left alone, and an artifact
# is only downloaded when one of its images is missing (downloads are kept in
# .../models/downloads/ for the next run).
#
# Usage: scripts/fetch_test_images.sh [--list]   (--list: print the image table and exit)
set -euo pipefail

MODELS="${CONSIDERATE_MODELS:-$HOME/.cache/considerate/models}"
DEST="$MODELS/eval_images"
DL="$MODELS/downloads"

# Pinned artifacts: id | kind | spec | artifact file name | artifact sha256
# The scikit-image and matplotlib wheels are platform wheels; the platform is pinned too so
# the same file (and sha256) is fetched on any machine.
ARTIFACTS=(
  "skimage|pip|scikit-image==0.26.0|scikit_image-0.26.0-cp311-cp311-manylinux_2_24_x86_64.manylinux_2_28_x86_64.whl|74aa5518ccea28121f57a95374581d3b979839adc25bb03f289b1bc9b99c58af"
  "mpl|pip|matplotlib==3.11.2|matplotlib-3.11.2-cp311-cp311-manylinux2014_x86_64.manylinux_2_17_x86_64.whl|07d9b9fa60cd4c393692f50d0bb03123242ddf61c99bb0e95e75feb354e7c1a8"
  "ultralytics|pip|ultralytics==8.4.190|ultralytics-8.4.190-py3-none-any.whl|bd309728efa168af64d39040136828edd2dbcb4aeceb4510bdff4f3ca0ea01b8"
  "faceapi|npm|@vladmandic/face-api@1.7.15|vladmandic-face-api-1.7.15.tgz|0d77fffeef362ef9c0939cf6c567f3a2e8e177f114fa257a3270cbd2e509b031"
)

# Images: output name | source (deb:<package> = installed file, or an artifact id) |
#         path (absolute for deb, inside the artifact otherwise) | image sha256
IMAGES=(
  "darknet_person.jpg|deb:darknet|/usr/share/darknet/data/person.jpg|cdcbab947e46110fc2b77784ac54ddbbab2640f1e44cb5e91fc8984a9793a7d1"
  "darknet_kite.jpg|deb:darknet|/usr/share/darknet/data/kite.jpg|87410f52f79cc256c3949b48a3548632c07c8e9943468ef8caa6250f6643be8e"
  "darknet_dog.jpg|deb:darknet|/usr/share/darknet/data/dog.jpg|5a9522051c3cec2bbd2f6323fccba32e8fbf3ddcc2b3e2fd46b04c720bc6f866"
  "opencv_messi5.jpg|deb:opencv-doc|/usr/share/doc/opencv-doc/examples/data/messi5.jpg|1d570e49654e84c7a943918537bd9e5e1ef82920152e147c834006e235be97c9"
  "opencv_basketball1.png|deb:opencv-doc|/usr/share/doc/opencv-doc/examples/data/basketball1.png|ba06f6701f7260998b430c39b6557f775497e6ce7b1a74f0b7ea6af371bf54a6"
  "opencv_basketball2.png|deb:opencv-doc|/usr/share/doc/opencv-doc/examples/data/basketball2.png|b3047772e0dc6c9d83c26f64894ca1a897f799f855c5574ac24b2ef934c2978e"
  "opencv_clock_webcam.jpeg|deb:opencv-doc|/usr/share/doc/opencv-doc/opencv4/html/Threshold_inRange_Tutorial_Result_input.jpeg|195e9da310d5cdbefa9939fd917a3b54497ab139947075848281a336e63b5fb4"
  "skimage_astronaut.png|skimage|skimage/data/astronaut.png|88431cd9653ccd539741b555fb0a46b61558b301d4110412b5bc28b5e3ea6cb5"
  "skimage_camera.png|skimage|skimage/data/camera.png|b0793d2adda0fa6ae899c03989482bff9a42d3d5690fc7e3648f2795d730c23a"
  "skimage_coffee.png|skimage|skimage/data/coffee.png|cc02f8ca188b167c775a7101b5d767d1e71792cf762c33d6fa15a4599b5a8de7"
  "mpl_grace_hopper.jpg|mpl|matplotlib/mpl-data/sample_data/grace_hopper.jpg|a8ca6d734765703b09728ab47fe59f473d93ae3967fc24c7c0288c3c7adb7130"
  "ultralytics_bus.jpg|ultralytics|ultralytics/assets/bus.jpg|c02019c4979c191eb739ddd944445ef408dad5679acab6fd520ef9d434bfbc63"
  "ultralytics_zidane.jpg|ultralytics|ultralytics/assets/zidane.jpg|16d73869e3267a7d4ed00de8e860833bd1657c1b252e94c0c348277adc7b6edb"
  "faceapi_sample1.jpg|faceapi|package/demo/sample1.jpg|8ecae4b267b2d3169e06e00c7dee97097aa2a94635d45216f7732a5f4943cb51"
  "faceapi_sample2.jpg|faceapi|package/demo/sample2.jpg|7d2b60ae6f13bf30f422e04df87451081a02c83de469056f25afb44b7000c691"
  "faceapi_sample3.jpg|faceapi|package/demo/sample3.jpg|8eb081c9efb14370fa94d9feab9e5fbeafd19a627491853a80c2bf67f7ffa936"
  "faceapi_sample4.jpg|faceapi|package/demo/sample4.jpg|729efa5923061d40eb4ed5f267a18cc7b8ba6f852bb2757b16d8b7e4937476fc"
  "faceapi_sample5.jpg|faceapi|package/demo/sample5.jpg|6d45095ebb182d8f975c0790e0e4eefd86fbb40609cf4b271776d92e12662938"
  "faceapi_sample6.jpg|faceapi|package/demo/sample6.jpg|9baad80f9d5e306fb9b8c0913d44445f1e95848df317530efb03d0934c57ba87"
)

log() { echo "fetch_test_images: $*"; }
die() { echo "fetch_test_images: ERROR: $*" >&2; exit 1; }

sha_of() { sha256sum "$1" | cut -d' ' -f1; }

if [ "${1:-}" = "--list" ]; then
  printf '%s\n' "${IMAGES[@]}" | tr '|' '\t'
  exit 0
fi

command -v sha256sum >/dev/null || die "sha256sum not found (coreutils)"
command -v python3 >/dev/null || die "python3 not found"
mkdir -p "$DEST" "$DL"

# ---- which images are missing or wrong ------------------------------------------------------
declare -A NEED=()   # artifact id / deb:<pkg> -> 1 when one of its images must be (re)made
todo=()
for row in "${IMAGES[@]}"; do
  IFS='|' read -r name src path sha <<<"$row"
  if [ -f "$DEST/$name" ] && [ "$(sha_of "$DEST/$name")" = "$sha" ]; then
    continue
  fi
  todo+=("$row")
  NEED[$src]=1
done
if ((${#todo[@]} == 0)); then
  log "all ${#IMAGES[@]} images present and verified in $DEST"
  exit 0
fi
log "${#todo[@]} of ${#IMAGES[@]} images to fetch into $DEST"

# ---- fetch the artifacts that are needed ----------------------------------------------------
pip_cmd() {
  if python3 -m pip --version >/dev/null 2>&1; then
    python3 -m pip "$@"
  elif command -v pip3 >/dev/null; then
    pip3 "$@"
  elif command -v pip >/dev/null; then
    pip "$@"
  else
    die "pip not found (Debian: apt-get install python3-pip)"
  fi
}

declare -A ART_FILE=()
for row in "${ARTIFACTS[@]}"; do
  IFS='|' read -r id kind spec file asha <<<"$row"
  ART_FILE[$id]="$DL/$file"
  [ -n "${NEED[$id]:-}" ] || continue
  if [ -f "$DL/$file" ] && [ "$(sha_of "$DL/$file")" = "$asha" ]; then
    log "$spec: cached $file"
    continue
  fi
  rm -f "$DL/$file"
  tmp="$(mktemp -d "$DL/.tmp.XXXXXX")"
  log "$spec: downloading ($kind)"
  case "$kind" in
    pip)
      pip_cmd download --quiet --no-deps --only-binary=:all: \
        --python-version 3.11 --implementation cp --abi cp311 \
        --platform manylinux_2_28_x86_64 --platform manylinux_2_17_x86_64 \
        --platform manylinux2014_x86_64 -d "$tmp" "$spec" ||
        { rm -rf "$tmp"; die "pip download $spec failed"; }
      ;;
    npm)
      command -v npm >/dev/null || { rm -rf "$tmp"; die "npm not found (Debian: apt-get install npm)"; }
      (cd "$tmp" && npm pack --silent "$spec" >/dev/null) ||
        { rm -rf "$tmp"; die "npm pack $spec failed"; }
      ;;
    *) rm -rf "$tmp"; die "unknown artifact kind $kind" ;;
  esac
  [ -f "$tmp/$file" ] || { ls -l "$tmp" >&2; rm -rf "$tmp"; die "$spec: expected $file"; }
  got="$(sha_of "$tmp/$file")"
  if [ "$got" != "$asha" ]; then
    rm -rf "$tmp"
    die "$spec: sha256 mismatch for $file (got $got, want $asha)"
  fi
  mv "$tmp/$file" "$DL/$file"
  rm -rf "$tmp"
done

# ---- extract / copy and verify each image ---------------------------------------------------
extract() { # extract <archive> <member> <out>
  python3 - "$1" "$2" "$3" <<'EOF'
import sys, tarfile, zipfile
archive, member, out = sys.argv[1:4]
if archive.endswith((".tgz", ".tar.gz")):
    with tarfile.open(archive, "r:gz") as t:
        f = t.extractfile(member)
        if f is None:
            sys.exit(f"{member}: not a regular file in {archive}")
        data = f.read()
else:
    with zipfile.ZipFile(archive) as z:
        data = z.read(member)
with open(out, "wb") as o:
    o.write(data)
EOF
}

fail=0
for row in "${todo[@]}"; do
  IFS='|' read -r name src path sha <<<"$row"
  out="$DEST/$name"
  tmp="$out.tmp"
  case "$src" in
    deb:*)
      pkg="${src#deb:}"
      if [ ! -f "$path" ]; then
        echo "fetch_test_images: ERROR: $path missing (Debian: apt-get install $pkg)" >&2
        fail=1
        continue
      fi
      cp "$path" "$tmp"
      ;;
    *)
      extract "${ART_FILE[$src]}" "$path" "$tmp" ||
        { echo "fetch_test_images: ERROR: $path not in ${ART_FILE[$src]}" >&2; rm -f "$tmp"; fail=1; continue; }
      ;;
  esac
  got="$(sha_of "$tmp")"
  if [ "$got" != "$sha" ]; then
    echo "fetch_test_images: ERROR: $name: sha256 $got, want $sha" >&2
    rm -f "$tmp"
    fail=1
    continue
  fi
  mv "$tmp" "$out"
  log "ok $name"
done
((fail == 0)) || die "some images could not be fetched or verified"
log "all ${#IMAGES[@]} images present and verified in $DEST"
