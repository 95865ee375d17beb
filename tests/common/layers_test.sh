#!/usr/bin/env bash
# The project's layers, checked on every #include: a file may include only
# its own layer and those below it.
#   common:  util < image < scene (with shading) < render < metrics < report
#   then     common < raster, raytrace (never each other) < suite, bench < app
# Prints each include that points up or sideways; exit 1 if there is one.
set -uo pipefail
root=${1:-$(cd "$(dirname "$0")/../.." && pwd)}
cd "$root"

# rank of a folder ("common/scene", "raster", …); shading shares scene's.
rank() {
  case $1 in
    common/util) echo 0 ;; common/image) echo 1 ;; common/scene | common/shading) echo 2 ;;
    common/render) echo 3 ;; common/metrics) echo 4 ;; common/report) echo 5 ;;
    raster | raytrace) echo 10 ;; suite | bench) echo 20 ;; app) echo 30 ;;
    *) echo -1 ;;
  esac
}
# the layer a path lies in: common/<sub> for common, else its top folder
layer() {
  local top=${1%%/*} rest=${1#*/}
  [[ $top == common ]] && echo "common/${rest%%/*}" || echo "$top"
}

bad=0
while IFS= read -r -d '' file; do
  from=$(layer "$file")
  from_rank=$(rank "$from")
  [[ $from_rank -lt 0 ]] && continue
  while IFS= read -r line; do
    target=${line#*\"}
    target=${target%\"*}
    to=$(layer "$target")
    to_rank=$(rank "$to")
    [[ $to_rank -lt 0 ]] && continue  # generated headers, the test tree
    if [[ $to_rank -gt $from_rank || ($to_rank -eq $from_rank && $to_rank -ge 10 && $to != "$from") ]]; then
      echo "layers: $file includes $target ($from may not depend on $to)"
      bad=1
    fi
  done < <(grep -E '^#include "[a-z_]+/' "$file")
done < <(find common raster raytrace suite bench app \( -name '*.h' -o -name '*.cpp' \) -print0)
[[ $bad -eq 0 ]] && echo "layers: every include points down"
exit $bad
