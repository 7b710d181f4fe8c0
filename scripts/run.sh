#!/usr/bin/env bash
# Installs missing Debian packages, builds the release preset and starts MicroSim.
# Arguments are passed to microsim (e.g. --lang de, --db PATH).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
scripts/install_deps.sh
cmake --preset release
cmake --build --preset release --target microsim microsim-cli
exec build/release/bin/microsim "$@"
