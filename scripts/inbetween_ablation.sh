#!/bin/sh
# The ablation table of docs/search.md: the salsa split, defaults with one change each.
#   scripts/inbetween_ablation.sh build/ci/app/chaoreo-cli [corpus folder]
cli=$1
S=${2:-${CHAOREO_CORPUS:-../shared/corpus}}/cmu-salsa-beemsoft
run() {
  label=$1; shift
  "$cli" eval-inbetween --train $S/60_01_scaled.bvh $S/61_01_scaled.bvh --test $S/60_10_scaled.bvh $S/61_10_scaled.bvh --source-fps 60 --methods chaoreo --lengths 15,30,45 --json "$@" |
  python3 -c "
import json,sys
d=json.load(sys.stdin); r={x['length']:x for x in d['rows']}
print('| $label | \`$*\` | ' + ' | '.join('%.3f'%r[n]['l2p'] for n in (15,30,45)) + ' | ' + ' | '.join('%.4f'%r[n]['npss'] for n in (15,30,45)) + ' |')"
}
run "defaults"
run "no exemplar detail on joints" --detail-gain 0
run "no root walk rotation (turns SLERPed)" --root-gain 0
run "root walk rotation as before (gain 0.3)" --root-gain 0.3
run "root walk rotation without its heading" --root-yaw-gain 0
run "no root travel from the walk" --root-travel-gain 0
run "no residual form (full walk)" --detail-gain 1 --root-gain 1 --root-travel-gain 1
run "no seams" --seam-half-life 0
run "no context-velocity cost" --velocity-weight 0
run "no travel cost" --travel-weight 0
run "root walk alone (no body cost)" --body-weight 0
run "no parent-walk preference" --parent-walk-factor 1
run "+ likelihood cost" --likelihood-weight 0.1
run "+ influence-diagram cost" --coordination-weight 0.3
run "+ straight-path cost" --straight-weight 1
run "short turns only" --short-turns
run "+ foot lock" --foot-lock
run "no foot pinning" --plant-tolerance 0
run "+ foot lock, fill speed 1.0" --foot-lock --foot-lock-fill-speed 1
run "one time warp" --warps 1
