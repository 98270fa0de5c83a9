#!/usr/bin/env bash
# Installs exactly the Debian 12 packages gvins needs. Idempotent: when everything is present it only
# checks (about a second) and touches nothing. Needs root (or sudo) only when something is missing.
set -euo pipefail

packages=(
  cmake g++ make pkg-config
  libeigen3-dev            # linear algebra
  libceres-dev             # factor-graph solver (2.1); brings glog and gflags
  libgoogle-glog-dev       # logging
  libopencv-dev            # visual front-end (4.6)
  libosmesa6-dev           # offscreen rendering, OSMesa backend
  libegl-dev libegl-mesa0 libgl-dev libgles-dev  # offscreen rendering, EGL surfaceless backend
  libassimp-dev            # scene loading (glTF, OBJ, PLY)
  libsundials-dev          # CVODE ground-truth integration (6.4)
  libyaml-cpp-dev          # configuration and scenario files
  libgtest-dev libgmock-dev  # unit tests
  libbenchmark-dev         # benchmarks
  python3-matplotlib python3-markdown  # report figures and report.html (tools/report/; brings python3-numpy)
  time                     # GNU time: peak memory in tools/measure_run_memory.sh (doc/memory.md)
  chromium                 # the report test looks at report.html in a real browser (headless screenshot)
  slurm-wlm munge          # a throw-away local Slurm for the slurm engine's test (tools/slurm_local.sh)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
# munge's and slurm's postinst would start their system daemons (init.d script or systemd unit). The tests start
# their own (tools/slurm_local.sh) and nothing here should keep running: a policy-rc.d that denies every start
# (Debian's invoke-rc.d interface, exit 101) for the duration of the install, unless the machine has one already.
policy=/usr/sbin/policy-rc.d
if [ ! -e "$policy" ]; then
  printf '#!/bin/sh\n# temporary, tools/setup_debian.sh: no service starts during its install\nexit 101\n' |
    "${sudo_cmd[@]}" tee "$policy" >/dev/null
  "${sudo_cmd[@]}" chmod 755 "$policy"
  trap '"${sudo_cmd[@]}" rm -f "$policy"' EXIT
fi
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
