#!/usr/bin/env bash
# Installs the Debian packages that phongview's build, tests and run need.
# A no-op when they are all present; as non-root it prints the command to run.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config git python3
  python3-glad                      # glad 2 generator: GL 3.3 core loader at configure time
  libglfw3-dev libglm-dev libimgui-dev libstb-dev
  libosmesa6-dev libegl-dev libegl1-mesa-dev libgl1-mesa-dri libgl-dev
  nlohmann-json3-dev libpng-dev zlib1g-dev libtinyobjloader-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  clang libclang-rt-14-dev          # libFuzzer and sanitizers
  clang-format                      # scripts/check-format.sh
  xvfb xauth                        # the window test runs under xvfb-run
  util-linux                        # setpriv: a CLI test runs one case as nobody
  python3-dev pybind11-dev python3-pybind11 python3-numpy   # the Python module (python/)
  python3-pytest                    # its tests
  dpkg-dev file                     # cpack -G DEB: dpkg-shlibdeps finds the package's dependencies
  strace                            # a CLI test counts the huge-page re-execution
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "phongview: all build and test packages are installed"
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "phongview: missing packages: ${missing[*]}" >&2
  echo "run: sudo apt-get update && sudo DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends ${missing[*]}" >&2
  exit 1
fi

echo "phongview: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
