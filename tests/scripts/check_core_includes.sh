#!/usr/bin/env bash
# Fails when a file under core/ includes GL, GLFW, glad or ImGui headers (core/ is pure maths + model).
set -u
dir=${1:-core}
hits=$(grep -rnE '#[[:space:]]*include[[:space:]]*[<"](GL/|GLFW/|glad/|imgui|backends/|GLES)' "$dir")
if [ -n "$hits" ]; then
  echo "core/ must not include graphics headers:" >&2
  echo "$hits" >&2
  exit 1
fi
echo "core/ includes no GL, GLFW, glad or ImGui headers ($(find "$dir" -name '*.[ch]pp' | wc -l) files checked)"
