#!/usr/bin/env bash
# core may include only core (and Eigen/std); io may include core but not cli.
set -u
src=$1
bad=0
if grep -rnE '#include +"(io|cli)/' "$src/core"; then bad=1; fi
if grep -rnE '#include +"cli/' "$src/io"; then bad=1; fi
if grep -rnE '#include +<(fmt|nlohmann|CLI)/' "$src/core"; then bad=1; fi
if ((bad)); then echo "layering violated (see lines above)"; exit 1; fi
echo "layering ok"
