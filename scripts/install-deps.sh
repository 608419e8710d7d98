#!/usr/bin/env bash
# Installs every Debian 12 package seatsim needs to build, test, render and report.
# Idempotent; run as root (apt-get). docs/architecture.md says why each package is there.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libeigen3-dev             # linear algebra
  libyaml-cpp-dev           # input decks
  nlohmann-json3-dev        # summary.json, recording.json, JSON Schema
  libcli11-dev              # command line
  libssl-dev                # SHA-256 of the deck (libcrypto)
  libosmesa6-dev            # headless OpenGL (frames)
  libassimp-dev zlib1g-dev  # meshes in
  libtinygltf-dev           # animation.glb out (glTF 2 written as built: unit rotations, static pose = first key)
  libpng-dev                # PNG frames
  ffmpeg                    # per-view films: MP4 (libx264) and WebM (libvpx-vp9); ffprobe for their tests
  libcsv-dev                # cells of CSV test files: RFC 4180 quoting, any separator
  libcairo2-dev             # PDF/SVG report, frame annotations
  libmstch-dev              # mustache templates for the HTML report
  fonts-dejavu-core         # fonts embedded in the PDF and drawn on frames
  libgtest-dev libgmock-dev # tests
  libbenchmark-dev          # benchmarks
  libmujoco-dev             # MuJoCo 2.2.2: the side-by-side benchmarks and the multibody oracle tests
  poppler-utils             # pdftotext/pdftoppm: report tests
  libxml2-utils             # xmllint: report tests check the HTML is well formed
  calculix-ccx              # an independent FE code the beam tests compare with
  chromium                  # headless browser: the report test screenshots report.html
  clang                     # scripts/fuzz.sh: libFuzzer needs clang (clang 14 on Debian 12)
  libclang-rt-14-dev        # libFuzzer and clang's ASan/UBSan runtimes (libclang_rt.fuzzer-x86_64.a);
                            # clang only recommends it, and --no-install-recommends skips it
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# npm (and Node.js with it): the build runs `npm ci` in tools/js for three.js (the interactive
# report's 3-D viewer, copied into every report) and the tests' glTF validator and puppeteer-core.
# Debian's package only when no npm is on the PATH: a NodeSource nodejs bundles its own, and
# Debian's npm would conflict with it.
command -v npm >/dev/null || missing+=(npm)
if ((${#missing[@]})); then
  if [[ $(id -u) -ne 0 ]]; then
    echo "seatsim: missing packages: ${missing[*]}; run this script as root" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
