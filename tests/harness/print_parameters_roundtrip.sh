#!/usr/bin/env bash
# Checks that `meshblend --print-parameters` writes a scene that reads back
# as the same scene (printing it again gives the same text), for the
# built-in default scene and every scene given, and that the default scene
# equals the shipped file given first. (The unit test
# SceneParameters.PrintedSceneReadsBackAsTheSameScene does the round trip of
# every shipped scene in one process, without 0.7 s of start-up per call.)
# usage: print_parameters_roundtrip.sh MESHBLEND WORKDIR DEFAULT_FILE [SCENE...]
set -eu
meshblend=$1
work=$2
shift 2
mkdir -p "$work"
"$meshblend" --print-parameters > "$work/default.prm"
"$meshblend" --print-parameters "$work/default.prm" > "$work/default_again.prm"
diff "$work/default.prm" "$work/default_again.prm"
"$meshblend" --print-parameters "$1" > "$work/shipped_default.prm"
diff "$work/default.prm" "$work/shipped_default.prm"
echo "the built-in default scene equals $1"
for scene in "$@"; do
  name=$(basename "$scene" .prm)
  "$meshblend" --print-parameters "$scene" > "$work/$name.prm"
  "$meshblend" --print-parameters "$work/$name.prm" > "$work/${name}_again.prm"
  diff "$work/$name.prm" "$work/${name}_again.prm"
  echo "round trip: $scene"
done
