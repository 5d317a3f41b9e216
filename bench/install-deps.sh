#!/usr/bin/env bash
# Installs what bench/run.sh needs: glint's build dependencies plus the bench-only
# packages (Debian's libembree-dev for the Embree peer). CI does not run this.
exec "$(dirname "${BASH_SOURCE[0]}")/../scripts/install-deps.sh" --bench
