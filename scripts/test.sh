#!/usr/bin/env bash
# Installs missing Debian packages, builds the ci preset (warnings as errors) and
# runs every test. GUI tests run under xvfb-run (wrapped by CTest itself).
# Ends with CTest's summary; exits non-zero on any failure.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
scripts/install_deps.sh
cmake --preset ci
cmake --build --preset ci
ctest --preset ci
