#!/usr/bin/env bash
# Documentation helper (not part of the build or the tests): renders one frame of a load-test
# run folder (written by `stalk shear|bend|compress|tension --out RUN_DIR`) to a PNG with
# scripts/render_frames.py under xvfb-run.
#
#   scripts/render_frames.sh RUN_DIR OUT.png [--frame N|last] [--colour displacement|layer|tensile_index]
#                            [--view oblique|side|end] [--cut] [more options: render_frames.py --help]
#
# Installs python3-vtk9, xvfb and xauth with apt-get when they are missing (via sudo when
# not root).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

if [ $# -lt 2 ]; then
  echo "usage: scripts/render_frames.sh RUN_DIR OUT.png [render_frames.py options...]" >&2
  exit 2
fi

"$root/scripts/install-packages.sh" python3-vtk9 xvfb xauth

# Debian's python3-vtk9 is installed for the system interpreter, which a pyenv/venv python3
# first on PATH is not: run that one (render_frames.py also reruns itself with it when the
# python3 it was started with cannot import VTK).
python=python3
if [ -x /usr/bin/python3 ]; then python=/usr/bin/python3; fi
exec xvfb-run -a -s "-screen 0 1920x1080x24" "$python" "$root/scripts/render_frames.py" "$@"
