# formFlowFoam: locations shared by scripts/bootstrap and etc/bashrc.
# Everything is derived at run time; override by exporting before sourcing.

# Debian's openfoam source package, unpacked (headers, wmake, etc, bin)
: "${FORMFLOW_OPENFOAM_SRC:=${XDG_CACHE_HOME:-$HOME/.cache}/formFlowFoam/OpenFOAM-v1912}"
export FORMFLOW_OPENFOAM_SRC

# The project's Python virtual environment (scripts/bootstrap makes it)
: "${FORMFLOW_VENV:=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd -P)/.venv}"
export FORMFLOW_VENV
