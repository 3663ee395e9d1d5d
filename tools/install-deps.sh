#!/bin/sh
# Installs what shadelab needs to build and test on Debian 12, from Debian's archive only.
# Runs as root, or through sudo otherwise. Packages already present are left as they are.
set -eu
packages="
  cmake ninja-build g++ pkg-config
  mesa-vulkan-drivers libvulkan-dev vulkan-validationlayers vulkan-tools
  glslang-tools glslang-dev spirv-tools
  libglm-dev libglfw3-dev libimgui-dev libcli11-dev nlohmann-json3-dev libtinyobjloader-dev libstb-dev zlib1g-dev
  xvfb libx11-dev
  libgtest-dev clang libclang-rt-14-dev
  python3-matplotlib
  libmeshoptimizer-dev glmark2-x11 glmark2-data hyperfine
  assimp-testmodels help2man
"
missing=""
for p in $packages; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
as_root=""
[ "$(id -u)" = 0 ] || as_root="sudo"
$as_root apt-get update -q
DEBIAN_FRONTEND=noninteractive $as_root apt-get install -y -q --no-install-recommends $missing
